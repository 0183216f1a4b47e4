#include "physics/physics_world.hpp"

#include <cmath>

namespace kpmp
{
    namespace
    {
        // Fixed bodies are tagged so contact checks need no lookup.
        constexpr uintptr_t kFixedTag = 1;
    }

    PhysicsWorld::PhysicsWorld(const Scene &scene, const SceneGeometry &geometry, const WorldState &state)
      : scene_(scene), world_(b2Vec2(0.0f, 0.0f))
    {
        world_.SetAllowSleeping(false);
        b2BodyDef groundDef;
        ground_ = world_.CreateBody(&groundDef);

        for (std::size_t i = 0; i < scene.fixed.size(); ++i)
        {
            b2BodyDef def;
            def.type = b2_staticBody;
            def.position.Set(static_cast<float>(scene.fixed[i].pose.x), static_cast<float>(scene.fixed[i].pose.y));
            def.angle = static_cast<float>(scene.fixed[i].pose.theta);
            def.userData.pointer = kFixedTag;
            b2Body *body = world_.CreateBody(&def);
            b2FixtureDef fd;
            fd.shape = &geometry.fixedShape(i);
            fd.friction = 0.5f;
            body->CreateFixture(&fd);
        }

        bodies_.reserve(1 + scene.movable.size());
        const Robot &r = scene.robot;
        addDynamicBody(geometry.robotShape(), state.bodies[0], r.mass, r.groundFriction, r.surfaceFriction,
                       isUnset(r.linearDamping) ? 0.0 : r.linearDamping, true);
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            const MovableObject &m = scene.movable[i];
            addDynamicBody(geometry.movableShape(i), state.bodies[1 + i], m.mass, m.groundFriction,
                           m.surfaceFriction, 0.0, false);
        }
    }

    void PhysicsWorld::addDynamicBody(const b2Shape &shape, const BodyState &s, double mass, double groundFriction,
                                      double surfaceFriction, double linearDamping, bool fixedRotation)
    {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(s.pose.x), static_cast<float>(s.pose.y));
        def.angle = static_cast<float>(s.pose.theta);
        def.linearVelocity.Set(static_cast<float>(s.vx), static_cast<float>(s.vy));
        def.angularVelocity = fixedRotation ? 0.0f : static_cast<float>(s.w);
        def.fixedRotation = fixedRotation;
        def.linearDamping = static_cast<float>(linearDamping);
        b2Body *body = world_.CreateBody(&def);

        b2FixtureDef fd;
        fd.shape = &shape;
        fd.friction = static_cast<float>(surfaceFriction);
        fd.restitution = 0.0f;
        fd.density = 1.0f;
        body->CreateFixture(&fd);
        // Set the mass exactly; the inertia scales with it from the unit-density shape.
        b2MassData md;
        body->GetMassData(&md);
        const float scale = static_cast<float>(mass) / md.mass;
        md.mass = static_cast<float>(mass);
        md.I *= scale;
        body->SetMassData(&md);

        const float normal = static_cast<float>(mass * scene_.physics.gravity);
        b2FrictionJointDef jd;
        jd.Initialize(ground_, body, body->GetWorldCenter());
        jd.maxForce = static_cast<float>(groundFriction) * normal;
        // The torque an evenly loaded contact patch resists with: mu*m*g*r, r = sqrt(2 I / m).
        const float centroidalI = body->GetInertia() - body->GetMass() * body->GetLocalCenter().LengthSquared();
        jd.maxTorque = jd.maxForce * std::sqrt(2.0f * std::max(centroidalI, 0.0f) / body->GetMass());
        world_.CreateJoint(&jd);
        bodies_.push_back(body);
    }

    bool PhysicsWorld::robotTouchesFixed() const
    {
        for (const b2ContactEdge *e = bodies_[0]->GetContactList(); e; e = e->next)
            if (e->contact->IsTouching() && e->other->GetUserData().pointer == kFixedTag)
                return true;
        return false;
    }

    bool PhysicsWorld::run(Vec2 force, int steps)
    {
        const Physics &p = scene_.physics;
        const b2Vec2 f(static_cast<float>(force.x), static_cast<float>(force.y));
        b2Body *robot = bodies_[0];
        for (int i = 0; i < steps; ++i)
        {
            robot->ApplyForceToCenter(f, true);
            world_.Step(static_cast<float>(p.timeStep), p.velocityIterations, p.positionIterations);
            if (robotTouchesFixed())
                return false;
        }
        return true;
    }

    void PhysicsWorld::read(WorldState &out) const
    {
        out.bodies.resize(bodies_.size());
        for (std::size_t i = 0; i < bodies_.size(); ++i)
        {
            const b2Body *b = bodies_[i];
            BodyState &s = out.bodies[i];
            s.pose.x = b->GetPosition().x;
            s.pose.y = b->GetPosition().y;
            s.pose.theta = std::remainder(static_cast<double>(b->GetAngle()), 2.0 * M_PI);
            s.vx = b->GetLinearVelocity().x;
            s.vy = b->GetLinearVelocity().y;
            s.w = b->GetAngularVelocity();
        }
    }
}  // namespace kpmp
