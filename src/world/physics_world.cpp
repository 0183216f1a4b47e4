#include "world/physics_world.hpp"

#include <algorithm>
#include <cmath>

#include "physics/body_helpers.hpp"

namespace kpmp
{
    PhysicsWorld::PhysicsWorld(const Scene &scene, const SceneGeometry &geometry, const WorldState &state,
                               const SimulatedBodies *simulate)
      : scene_(scene), robot_(geometry.robot()), world_(b2Vec2(0.0f, 0.0f)), start_(state)
    {
        world_.SetAllowSleeping(false);
        b2BodyDef groundDef;
        ground_ = world_.CreateBody(&groundDef);

        for (std::size_t i = 0; i < scene.fixed.size(); ++i)
        {
            if (simulate && !simulate->fixed[i])
                continue;
            b2BodyDef def;
            def.type = b2_staticBody;
            def.position.Set(static_cast<float>(scene.fixed[i].pose.x), static_cast<float>(scene.fixed[i].pose.y));
            def.angle = static_cast<float>(scene.fixed[i].pose.theta);
            def.userData.pointer = kFixedBodyTag;
            b2Body *body = world_.CreateBody(&def);
            b2FixtureDef fd;
            fd.shape = &geometry.fixedShape(i);
            fd.friction = 0.5f;
            body->CreateFixture(&fd);
        }

        bodies_.reserve(state.bodies.size());
        robot_.build(world_, ground_, state, bodies_);
        robotBodies_ = bodies_.size();
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            if (simulate && !simulate->objects[i])
                bodies_.push_back(nullptr);
            else
                addObject(geometry.movableShape(i), state.object(i), scene.movable[i]);
        }
    }

    void PhysicsWorld::addObject(const b2Shape &shape, const BodyState &s, const MovableObject &m)
    {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(s.pose.x), static_cast<float>(s.pose.y));
        def.angle = static_cast<float>(s.pose.theta);
        def.linearVelocity.Set(static_cast<float>(s.vx), static_cast<float>(s.vy));
        def.angularVelocity = static_cast<float>(s.w);
        def.userData.pointer = kObjectBodyTag;
        b2Body *body = world_.CreateBody(&def);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.friction = static_cast<float>(m.surfaceFriction);
        fd.density = 1.0f;
        body->CreateFixture(&fd);
        setExactMass(body, m.mass);
        addFloorFriction(world_, ground_, body, m.groundFriction, scene_.physics.gravity);
        bodies_.push_back(body);
    }

    bool PhysicsWorld::robotTouches(uintptr_t tag) const
    {
        for (std::size_t b = 0; b < robotBodies_; ++b)
            for (const b2ContactEdge *e = bodies_[b]->GetContactList(); e; e = e->next)
                if (e->contact->IsTouching() && e->other->GetUserData().pointer == tag)
                    return true;
        return false;
    }

    void PhysicsWorld::observe(RunWatch &watch) const
    {
        for (std::size_t i = robotBodies_; i < bodies_.size(); ++i)
            if (bodies_[i])
                watch.peakObjectSpeed =
                    std::max(watch.peakObjectSpeed, static_cast<double>(bodies_[i]->GetLinearVelocity().Length()));
        watch.contactSteps += robotTouches(kObjectBodyTag) ? 1 : 0;
    }

    bool PhysicsWorld::run(const Actuation &a, int steps, RunWatch *watch)
    {
        const Physics &p = scene_.physics;
        for (int i = 0; i < steps; ++i)
        {
            robot_.actuate(bodies_, a);
            world_.Step(static_cast<float>(p.timeStep), p.velocityIterations, p.positionIterations);
            if (watch)
                observe(*watch);
            if (robotTouches(kFixedBodyTag))
                return false;
        }
        return true;
    }

    void PhysicsWorld::read(WorldState &out) const
    {
        out.bodies.resize(bodies_.size());
        out.robotBodies = robotBodies_;
        out.tool = robot_.toolBody();
        for (std::size_t i = 0; i < bodies_.size(); ++i)
        {
            const b2Body *b = bodies_[i];
            BodyState &s = out.bodies[i];
            if (!b)
            {
                s = start_.bodies[i];  // out of reach: at rest where it was
                continue;
            }
            s.pose.x = b->GetPosition().x;
            s.pose.y = b->GetPosition().y;
            s.pose.theta = std::remainder(static_cast<double>(b->GetAngle()), 2.0 * M_PI);
            s.vx = b->GetLinearVelocity().x;
            s.vy = b->GetLinearVelocity().y;
            s.w = b->GetAngularVelocity();
        }
    }
}  // namespace kpmp
