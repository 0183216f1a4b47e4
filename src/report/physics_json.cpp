// The start's Box2D world described for another engine (a game's own physics
// executing a kpmp plan): every dynamic body's mass, inertia, damping and
// surface friction, its floor friction, and the joints between bodies, read
// from the world kpmp itself builds, so nothing is described twice.
#include <nlohmann/json.hpp>

#include "report/reports.hpp"
#include "robot/robot_kind.hpp"
#include "world/physics_world.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        json vec(const b2Vec2 &v)
        {
            return {v.x, v.y};
        }
    }  // namespace

    nlohmann::json physicsJson(const LoadedScene &ls)
    {
        const Scene &s = ls.scene;
        const WorldState start = startWorldState(s, ls.geometry->robot());
        PhysicsWorld world(s, *ls.geometry, start);
        const std::vector<b2Body *> &bodies = world.bodies();
        const std::size_t robotBodies = start.robotBodies;
        // A body's name in the description: robot body k, object i, or the static ground.
        const auto name = [&](const b2Body *b) -> json {
            for (std::size_t k = 0; k < bodies.size(); ++k)
                if (bodies[k] == b)
                    return k < robotBodies ? json{{"robot", k}} : json{{"object", k - robotBodies}};
            return "ground";
        };
        json described = json::array();
        for (std::size_t k = 0; k < bodies.size(); ++k)
        {
            b2Body *b = bodies[k];
            b2Fixture *f = b->GetFixtureList();
            json d = name(b);
            d["mass"] = b->GetMass();
            d["inertia"] = b->GetInertia() - b->GetMass() * b->GetLocalCenter().LengthSquared();  // about the centre
            d["local_centre"] = vec(b->GetLocalCenter());
            d["linear_damping"] = b->GetLinearDamping();
            d["angular_damping"] = b->GetAngularDamping();
            d["fixed_rotation"] = b->IsFixedRotation();
            d["friction"] = f ? f->GetFriction() : 0.0f;
            d["collides"] = f ? !f->IsSensor() && f->GetFilterData().maskBits != 0 : false;
            // Box2D's collision filter: an arm's bodies share a negative group, so that its links never
            // meet each other (a rebuild without it jams the arm's joints where two links cross).
            const b2Filter filter = f ? f->GetFilterData() : b2Filter();
            d["filter"] = {{"category", filter.categoryBits}, {"mask", filter.maskBits}, {"group", filter.groupIndex}};
            described.push_back(d);
        }
        // A joint's anchor on a body of the description is in that body's frame; on the ground, in the
        // world's. kpmp hangs an arm on a static body of its own at the arm's base, whose frame is not
        // the world's: its local anchor (0, 0) would put a rebuilt arm's base at the origin.
        const auto anchor = [&](const b2Body *b, const b2Vec2 &local) {
            return name(b).is_string() ? vec(b->GetWorldPoint(local)) : vec(local);
        };
        json joints = json::array();
        for (b2Joint *j = world.box2d().GetJointList(); j; j = j->GetNext())
        {
            json d = {{"a", name(j->GetBodyA())}, {"b", name(j->GetBodyB())}};
            if (j->GetType() == e_frictionJoint)
            {
                const auto *fj = static_cast<b2FrictionJoint *>(j);
                d["type"] = "friction";
                d["max_force"] = fj->GetMaxForce();
                d["max_torque"] = fj->GetMaxTorque();
            }
            else if (j->GetType() == e_revoluteJoint)
            {
                auto *rj = static_cast<b2RevoluteJoint *>(j);
                d["type"] = "revolute";
                d["anchor_a"] = anchor(rj->GetBodyA(), rj->GetLocalAnchorA());
                d["anchor_b"] = anchor(rj->GetBodyB(), rj->GetLocalAnchorB());
                d["reference_angle"] = rj->GetReferenceAngle();
                d["limit"] = rj->IsLimitEnabled() ? json{rj->GetLowerLimit(), rj->GetUpperLimit()} : json();
                d["motor_torque"] = rj->IsMotorEnabled() ? json(rj->GetMaxMotorTorque()) : json();
            }
            else if (j->GetType() == e_weldJoint)
            {
                auto *wj = static_cast<b2WeldJoint *>(j);
                d["type"] = "weld";  // an arm's end effector on its last link
                d["anchor_a"] = anchor(wj->GetBodyA(), wj->GetLocalAnchorA());
                d["anchor_b"] = anchor(wj->GetBodyB(), wj->GetLocalAnchorB());
                d["reference_angle"] = wj->GetReferenceAngle();
            }
            else
                d["type"] = "other";
            joints.push_back(d);
        }
        float fixedFriction = 0.0f;  // what the scene's fixed bodies give a body touching them
        for (b2Body *b = world.box2d().GetBodyList(); b; b = b->GetNext())
            if (b->GetType() == b2_staticBody && b->GetUserData().pointer == kFixedBodyTag && b->GetFixtureList())
                fixedFriction = b->GetFixtureList()->GetFriction();
        json motors;
        s.robot.kind->describeMotors(s.robot, motors);
        return {{"time_step", s.physics.timeStep},
                {"velocity_iterations", s.physics.velocityIterations},
                {"position_iterations", s.physics.positionIterations},
                {"steps_per_propagation", s.physics.stepsPerPropagation},
                {"fixed_friction", fixedFriction},
                {"bodies", described},
                {"joints", joints},
                {"motors", motors}};
    }
}  // namespace kpmp
