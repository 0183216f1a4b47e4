#include "world/physics_world.hpp"

#include <algorithm>
#include <cmath>

#include "physics/body_helpers.hpp"
#include "physics/shapes.hpp"

namespace kpmp
{
    PhysicsWorld::PhysicsWorld(const Scene &scene, const SceneGeometry &geometry, const WorldState &state,
                               const SimulatedBodies *simulate)
      : scene_(scene), geometry_(geometry), robot_(geometry.robot()), world_(b2Vec2(0.0f, 0.0f)), start_(state)
    {
        world_.SetAllowSleeping(false);
        b2BodyDef groundDef;
        ground_ = world_.CreateBody(&groundDef);

        for (std::size_t i = 0; i < scene.fixed.size(); ++i)
        {
            if (simulate && !simulate->fixed[i])
            {
                addPlaceholder(geometry.fixedShape(i), scene.fixed[i].pose);
                continue;
            }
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
            {
                addPlaceholder(geometry.movableShape(i), state.object(i).pose);
                bodies_.push_back(nullptr);
            }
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
        def.userData.pointer = objectUserData(bodies_.size() - robotBodies_);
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

    void PhysicsWorld::addPlaceholder(const b2Shape &shape, const Pose &pose)
    {
        // Static: never integrated, never in an island; a sensor: never in a
        // contact constraint, and Box2D's time of impact skips it.
        b2BodyDef def;
        def.type = b2_staticBody;
        def.position.Set(static_cast<float>(pose.x), static_cast<float>(pose.y));
        def.angle = static_cast<float>(pose.theta);
        def.userData.pointer = kCulledBodyTag;
        b2Body *body = world_.CreateBody(&def);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.isSensor = true;
        body->CreateFixture(&fd);
        ++placeholders_;
    }

    bool PhysicsWorld::reachedCulled(bool nextStep) const
    {
        if (placeholders_ == 0)
            return false;
        // A sensor's contact is touching when the shapes (with their skins) overlap. A real
        // contact's manifold may hold points before that, at corners: so the bodies as they stand
        // now are also tested as the next step's collision pass will test them, with Box2D's own
        // manifold. (Before the first step, the reach bound answers for that: bodiesInReach.)
        const auto culled = [](const b2Fixture *f) {
            // Box2D 2.4 has no const accessor for a body's user data.
            return const_cast<b2Body *>(f->GetBody())->GetUserData().pointer == kCulledBodyTag;
        };
        for (const b2Contact *c = world_.GetContactList(); c; c = c->GetNext())
        {
            const b2Fixture *a = c->GetFixtureA(), *b = c->GetFixtureB();
            if (!culled(a) && !culled(b))
                continue;
            if (c->IsTouching() ||
                (nextStep && manifoldTouch(*a->GetShape(), a->GetBody()->GetTransform(), *b->GetShape(),
                                           b->GetBody()->GetTransform())))
                return true;
        }
        return false;
    }

    bool PhysicsWorld::robotTouches(uintptr_t tag) const
    {
        for (std::size_t b = 0; b < robotBodies_; ++b)
            for (const b2ContactEdge *e = bodies_[b]->GetContactList(); e; e = e->next)
                if (e->contact->IsTouching() && (e->other->GetUserData().pointer & kTagBits) == tag)
                    return true;
        return false;
    }

    void PhysicsWorld::robotTouchesObjects(std::vector<RobotTouch> &out) const
    {
        out.clear();
        for (std::size_t b = 0; b < robotBodies_; ++b)
            for (const b2ContactEdge *e = bodies_[b]->GetContactList(); e; e = e->next)
            {
                const uintptr_t data = e->other->GetUserData().pointer;
                if ((data & kTagBits) != kObjectBodyTag)
                    continue;
                // Box2D's flag is from this step's collision pass, before the solver moved
                // the bodies: a graze may be over by now. Its manifold at the bodies as they
                // stand now is what the next step's pass acts on: the rule judges both here.
                const b2Contact *c = e->contact;
                if (c->IsTouching() ||
                    manifoldTouch(*c->GetFixtureA()->GetShape(), c->GetFixtureA()->GetBody()->GetTransform(),
                                  *c->GetFixtureB()->GetShape(), c->GetFixtureB()->GetBody()->GetTransform()))
                    out.push_back({b, static_cast<std::size_t>(data >> 2)});
            }
    }

    void PhysicsWorld::observe(RunWatch &watch, std::vector<b2Vec2> &was) const
    {
        // An object's speed over the Box2D step, from how far it went: its velocity, and what
        // the position solver moved it besides (bodies pressed apart move without velocity). So
        // no propagation's mean object speed exceeds the peak.
        const float perSecond = static_cast<float>(1.0 / scene_.physics.timeStep);
        for (std::size_t i = robotBodies_; i < bodies_.size(); ++i)
            if (bodies_[i])
            {
                const b2Vec2 at = bodies_[i]->GetPosition();
                const double speed = std::max(bodies_[i]->GetLinearVelocity().Length(), perSecond * (at - was[i]).Length());
                watch.peakObjectSpeed = std::max(watch.peakObjectSpeed, speed);
                was[i] = at;
            }
        watch.contactSteps += robotTouches(kObjectBodyTag) ? 1 : 0;
    }

    RunEnd PhysicsWorld::run(const Actuation &a, int steps, RunWatch *watch, const StepRule *rule)
    {
        const Physics &p = scene_.physics;
        thread_local WorldState now;
        thread_local std::vector<RobotTouch> touches;
        thread_local std::vector<b2Vec2> was;  // the bodies' positions before the step (watch)
        if (watch)
        {
            was.assign(bodies_.size(), b2Vec2_zero);
            for (std::size_t i = robotBodies_; i < bodies_.size(); ++i)
                if (bodies_[i])
                    was[i] = bodies_[i]->GetPosition();
        }
        for (int i = 0; i < steps; ++i)
        {
            robot_.actuate(bodies_, a);
            world_.Step(static_cast<float>(p.timeStep), p.velocityIterations, p.positionIterations);
            // The step's collision pass ran before its solver: a body left out
            // that is touching now took part in this step in a full world.
            if (reachedCulled(i + 1 < steps))
                return RunEnd::ReachedCulled;
            if (watch)
                observe(*watch, was);
            if (robotTouches(kFixedBodyTag))
                return RunEnd::Forbidden;
            if (rule)
            {
                robotTouchesObjects(touches);
                if (!touches.empty() || rule->everyStep())
                {
                    read(now);
                    if (rule->broken(now, touches))
                        return RunEnd::Forbidden;
                }
            }
        }
        return RunEnd::Completed;
    }

    BodyState outOfReach(const BodyState &was, const b2Vec2 &localCentre)
    {
        // In float, its origin recomputed from its centre of mass as every Box2D step does.
        const b2Transform xf = toB2Transform(was.pose);
        const b2Vec2 centre = b2Mul(xf, localCentre);
        const b2Vec2 origin = centre - b2Mul(xf.q, localCentre);
        BodyState s;
        s.pose.x = origin.x;
        s.pose.y = origin.y;
        s.pose.theta = std::remainder(static_cast<double>(static_cast<float>(was.pose.theta)), 2.0 * M_PI);
        s.vx = static_cast<float>(was.vx);
        s.vy = static_cast<float>(was.vy);
        s.w = static_cast<float>(was.w);
        return s;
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
                s = outOfReach(start_.bodies[i], geometry_.movableCentre(i - robotBodies_));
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
