#include "robot/robot_model.hpp"

#include <algorithm>
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "physics/body_helpers.hpp"
#include "physics/shapes.hpp"
#include "robot/robot_kind.hpp"

namespace ob = ompl::base;

namespace kpmp
{
    double RobotModel::bodyRadius(std::size_t body) const
    {
        return shapeRadius(bodyShape(body));
    }

    b2Body *RobotModel::makeBody(b2World &world, const b2Shape &shape, const BodyState &s, double mass, bool collides,
                                 bool fixedRotation) const
    {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(s.pose.x), static_cast<float>(s.pose.y));
        def.angle = static_cast<float>(s.pose.theta);
        def.linearVelocity.Set(static_cast<float>(s.vx), static_cast<float>(s.vy));
        def.angularVelocity = fixedRotation ? 0.0f : static_cast<float>(s.w);
        def.fixedRotation = fixedRotation;
        b2Body *body = world.CreateBody(&def);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.friction = static_cast<float>(scene_.robot.surfaceFriction);
        fd.density = 1.0f;
        if (!collides)
            fd.filter.maskBits = 0;
        body->CreateFixture(&fd);
        setExactMass(body, mass);
        return body;
    }

    RobotModel::Sweep RobotModel::sweep(const WorldState &w, double seconds, double extraSpeed, const Actuation &a) const
    {
        const BodyState &tool = w.bodies[toolBody()];
        Sweep s;
        s.centre = {tool.pose.x, tool.pose.y};
        for (std::size_t b = 0; b < bodyCount(); ++b)
            s.radius = std::max(s.radius, std::hypot(w.bodies[b].pose.x - tool.pose.x, w.bodies[b].pose.y - tool.pose.y) +
                                              bodyRadius(b));
        const double speed = std::hypot(tool.vx, tool.vy) + extraSpeed;
        // Friction, damping and tyre grip only slow it or turn it: the force the
        // actuators apply over the step is all that speeds it up.
        const double accel = std::min(length(a.force), scene_.robot.maxForce) / scene_.robot.mass;
        s.centreTravel = speed * seconds + 0.5 * accel * seconds * seconds;
        s.travel = s.centreTravel + (rotates() ? 2.0 * s.radius : 0.0);
        // An arc of r theta is shorter than the half turn's 2 r for theta < 2.
        s.likelyTravel =
            s.centreTravel +
            (rotates() ? s.radius * std::min(2.0, likelyTurn(w, seconds, speed + accel * seconds)) : 0.0);
        return s;
    }

    std::unique_ptr<RobotModel> makeRobotModel(const Scene &scene)
    {
        return scene.robot.kind->makeModel(scene);
    }

    WorldState startWorldState(const Scene &scene, const RobotModel &robot)
    {
        WorldState w;
        w.robotBodies = robot.bodyCount();
        w.tool = robot.toolBody();
        w.bodies.assign(w.robotBodies + scene.movable.size(), BodyState{});
        robot.start(w);
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            const MovableObject &m = scene.movable[i];
            w.object(i).pose = m.pose;
            w.object(i).vx = m.velocity.vx;
            w.object(i).vy = m.velocity.vy;
            w.object(i).w = m.velocity.w;
        }
        return w;
    }

    BodySpaces bodySpaces(const Scene &scene)
    {
        const Workspace &ws = scene.workspace;
        auto se2 = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds pb(2);
        pb.setLow(0, ws.min.x);
        pb.setHigh(0, ws.max.x);
        pb.setLow(1, ws.min.y);
        pb.setHigh(1, ws.max.y);
        se2->setBounds(pb);
        auto vel = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds vb(3);
        vb.setLow(-scene.physics.maxLinearSpeed);
        vb.setHigh(scene.physics.maxLinearSpeed);
        vb.setLow(2, -scene.physics.maxAngularSpeed);
        vb.setHigh(2, scene.physics.maxAngularSpeed);
        vel->setBounds(vb);
        return {se2, vel};
    }

    void addBodySubspaces(ob::CompoundStateSpace &space, const Scene &scene, double poseWeight, double velocityWeight)
    {
        const BodySpaces b = bodySpaces(scene);
        space.addSubspace(b.pose, poseWeight);
        space.addSubspace(b.velocity, velocityWeight);
    }

    void readBody(const ob::CompoundState *state, unsigned subspace, BodyState &s)
    {
        const auto *p = state->as<ob::SE2StateSpace::StateType>(subspace);
        const double *v = state->as<ob::RealVectorStateSpace::StateType>(subspace + 1)->values;
        s.pose = {p->getX(), p->getY(), p->getYaw()};
        s.vx = v[0];
        s.vy = v[1];
        s.w = v[2];
    }

    void writeBody(const BodyState &s, ob::CompoundState *state, unsigned subspace)
    {
        auto *p = state->as<ob::SE2StateSpace::StateType>(subspace);
        p->setXY(s.pose.x, s.pose.y);
        p->setYaw(s.pose.theta);
        double *v = state->as<ob::RealVectorStateSpace::StateType>(subspace + 1)->values;
        v[0] = s.vx;
        v[1] = s.vy;
        v[2] = s.w;
    }
}  // namespace kpmp
