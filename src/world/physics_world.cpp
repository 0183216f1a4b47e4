#include "world/physics_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "physics/body_helpers.hpp"
#include "physics/shapes.hpp"

namespace kpmp
{
    namespace
    {
        /// Canonical fixture ids (ContactOrder): the place of a fixture in the world of every
        /// body, the same in every world that holds it.
        constexpr std::uint64_t kFixedIds = 0, kRobotIds = 1ull << 40, kObjectIds = 2ull << 40;
    }  // namespace

    PhysicsWorld::PhysicsWorld(const Scene &scene, const SceneGeometry &geometry, const WorldState &state,
                               const SimulatedBodies *simulate)
      : scene_(scene), geometry_(geometry), robot_(geometry.robot()), world_(b2Vec2(0.0f, 0.0f)), start_(state),
        simulate_(simulate && simulate->culled > 0 ? simulate : nullptr)
    {
        world_.SetAllowSleeping(false);  // no sleeping of Box2D's: only the sleepers below
        world_.SetContactListener(&sleepers_);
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
            contacts_.name(body->CreateFixture(&fd), kFixedIds + i);
        }

        bodies_.reserve(state.bodies.size());
        robot_.build(world_, ground_, state, bodies_);
        robotBodies_ = bodies_.size();
        std::uint64_t part = kRobotIds;
        for (b2Body *body : bodies_)
            for (b2Fixture *f = body->GetFixtureList(); f; f = f->GetNext())
                contacts_.name(f, part++);
        // Objects in ascending order (the islands are seeded in body-creation order, which keeps
        // the full world's order); only those simulated are visited.
        bodies_.resize(robotBodies_ + scene.movable.size(), nullptr);
        built_.reserve(robotBodies_ + (simulate ? simulate->simulatedList.size() : scene.movable.size()));
        for (std::size_t b = 0; b < robotBodies_; ++b)
            built_.push_back(b);
        const auto add = [&](std::size_t i) {
            addObject(i, geometry.movableShape(i), state.object(i), scene.movable[i]);
            built_.push_back(robotBodies_ + i);
        };
        if (simulate)
            for (std::size_t i : simulate->simulatedList)
                add(i);
        else
            for (std::size_t i = 0; i < scene.movable.size(); ++i)
                add(i);
    }

    void PhysicsWorld::addObject(std::size_t i, const b2Shape &shape, const BodyState &s, const MovableObject &m)
    {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(static_cast<float>(s.pose.x), static_cast<float>(s.pose.y));
        def.angle = static_cast<float>(s.pose.theta);
        def.linearVelocity.Set(static_cast<float>(s.vx), static_cast<float>(s.vy));
        def.angularVelocity = static_cast<float>(s.w);
        def.userData.pointer = objectUserData(i);
        b2Body *body = world_.CreateBody(&def);
        b2FixtureDef fd;
        fd.shape = &shape;
        fd.friction = static_cast<float>(m.surfaceFriction);
        fd.density = 1.0f;
        contacts_.name(body->CreateFixture(&fd), kObjectIds + i);
        setExactMass(body, m.mass);
        addFloorFriction(world_, ground_, body, m.groundFriction, scene_.physics.gravity);
        bodies_[robotBodies_ + i] = body;
    }

    namespace
    {
        /// Would a fixture filtered by `filter` collide with an object's or a fixed body's fixture
        /// (Box2D's default filter data)? A robot part that collides with nothing does not.
        bool collidesWithScene(const b2Filter &filter)
        {
            const b2Filter scene;
            return (filter.maskBits & scene.categoryBits) != 0 && (filter.categoryBits & scene.maskBits) != 0;
        }
    }  // namespace

    bool PhysicsWorld::reachesCulled(const b2Body &body, const b2Fixture &fixture) const
    {
        // The fixture's box from the step just done (its sweep, skins included), against the
        // boxes of the bodies left out; where they overlap, Box2D's manifold decides, as the
        // next step's collision pass would in the world of every body: a manifold with points
        // at corners comes before the shapes overlap.
        const b2AABB &box = fixture.GetAABB(0);
        const b2Shape &shape = *fixture.GetShape();
        const b2Transform &at = body.GetTransform();
        bool reached = false;
        const auto touches = [&](std::size_t j) {
            return manifoldTouch(shape, at, geometry_.movableShape(j), toB2Transform(start_.object(j).pose));
        };
        // The objects at rest where the scene puts them lie inside their boxes in the rest index;
        // the others' boxes the reach bound computed.
        const RestIndex &rest = *simulate_->rest;
        rest.grid().near(box, 0.0f, 0, [&](std::size_t j) {
            if (!reached && !simulate_->objects[j] && !simulate_->moved[j] && b2TestOverlap(box, rest.box(j)))
                reached = touches(j);
        });
        for (std::size_t j : simulate_->movedList())
            if (!reached && !simulate_->objects[j] && b2TestOverlap(box, simulate_->boxes[j]))
                reached = touches(j);
        for (std::size_t f = 0; f < scene_.fixed.size() && !reached; ++f)
            reached = !simulate_->fixed[f] && b2TestOverlap(box, geometry_.fixedBox(f)) &&
                      manifoldTouch(shape, at, geometry_.fixedShape(f), toB2Transform(scene_.fixed[f].pose));
        return reached;
    }

    bool PhysicsWorld::reachedCulled() const
    {
        if (!simulate_)
            return false;
        // (Before the first step, the reach bound answers: bodiesInReach.)
        for (std::size_t b : built_)
            for (const b2Fixture *f = bodies_[b]->GetFixtureList(); f; f = f->GetNext())
                if (collidesWithScene(f->GetFilterData()) && reachesCulled(*bodies_[b], *f))
                    return true;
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
        for (std::size_t i : built_)
            if (i >= robotBodies_)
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
        bool nowRead = false;  // has this run read the whole world into `now`?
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
            contacts_.create();
            world_.Step(static_cast<float>(p.timeStep), p.velocityIterations, p.positionIterations);
            ++stepsRun_;
            if (stepsRun_ == 1 && p.culling)  // culling off: every body awake, the reference
                asleep_ = sleepers_.putToSleep(bodies_, built_, robotBodies_, start_);
            // Checked after the last step too: the world of every body might have met a fixed body
            // left out in the step's time-of-impact pass.
            if (reachedCulled())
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
                    // The bodies left out read once a run: they stay where they were.
                    read(now, nowRead ? Bodies::Simulated : Bodies::All);
                    nowRead = true;
                    // A culled run's objects off the rest index: those it simulates and those it
                    // left out off it (the others it reads as they were, at rest in the index).
                    if (rule->broken(now, touches, simulate_ ? &simulate_->mayBeOffRest : nullptr))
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
        s.pose.theta = wrapAngle(static_cast<double>(static_cast<float>(was.pose.theta)));
        s.vx = static_cast<float>(was.vx);
        s.vy = static_cast<float>(was.vy);
        s.w = static_cast<float>(was.w);
        return s;
    }

    bool heldAsIs(const Pose &pose, const b2Vec2 &localCentre, Pose *heldAt)
    {
        BodyState s;
        s.pose = pose;
        const Pose held = outOfReach(s, localCentre).pose;
        if (std::memcmp(&held, &pose, sizeof(Pose)) == 0)
            return true;
        if (heldAt)
            *heldAt = held;
        return false;
    }

    void PhysicsWorld::read(WorldState &out) const
    {
        read(out, Bodies::All);
    }

    void PhysicsWorld::read(WorldState &out, std::vector<std::size_t> &changed) const
    {
        read(out, Bodies::All, &changed);
    }

    namespace
    {
        /// The last outOfReach answer per body place, on this thread. Most bodies a propagation
        /// leaves out are the same, bit for bit, in every state of a search (objects never
        /// touched), so their answer is looked up instead of computed again; an entry is used only
        /// for the same input bits and centre, so it is exact whatever scene asked last.
        struct OutOfReachMemo
        {
            BodyState in, out;
            b2Vec2 centre{0.0f, 0.0f};
            bool valid = false;
            bool same = false;  ///< `out` is `in`, bit for bit (a body Box2D's rounding already left so)
        };

        bool sameBits(const BodyState &a, const BodyState &b)
        {
            return std::memcmp(&a, &b, sizeof(BodyState)) == 0;
        }
    }  // namespace

    void PhysicsWorld::readChanged(WorldState &out, std::vector<std::size_t> &changed) const
    {
        const std::vector<std::size_t> *offScene = simulate_ ? simulate_->offScene : nullptr;
        if (!offScene || out.bodies.size() != bodies_.size())
        {
            read(out, Bodies::All, &changed);
            return;
        }
        // Simulated bodies as Box2D leaves them; of those left out, only the ones Box2D's rounding
        // may move: off their scene poses (the state's list) or moved by it at their scene poses
        // (the rest index's). Every other body left out reads back as `out` already holds it.
        read(out, Bodies::Simulated, &changed);
        const std::size_t sorted = changed.size();
        const auto leftOut = [&](std::size_t i) {
            const std::size_t b = robotBodies_ + i;
            if (bodies_[b])
                return;
            const BodyState &was = start_.bodies[b];
            const BodyState back = outOfReach(was, geometry_.movableCentre(i));
            if (!sameBits(back, was))
            {
                out.bodies[b] = back;
                changed.push_back(i);
            }
        };
        for (std::size_t i : *offScene)
            leftOut(i);
        const RestIndex &rest = geometry_.rest();
        for (std::size_t i : rest.roundedAtRest())
            if (rest.atScenePose(i, start_.object(i)))
                leftOut(i);
        if (changed.size() > sorted)
            std::sort(changed.begin(), changed.end());
    }

    void PhysicsWorld::read(WorldState &out, Bodies which, std::vector<std::size_t> *changed) const
    {
        if (changed)
            changed->clear();
        out.bodies.resize(bodies_.size());
        out.robotBodies = robotBodies_;
        out.tool = robot_.toolBody();
        thread_local std::vector<OutOfReachMemo> memoStore;
        std::vector<OutOfReachMemo> &memo = memoStore;
        if (which == Bodies::All && memo.size() < bodies_.size())
            memo.resize(bodies_.size());
        for (std::size_t i = 0; i < bodies_.size(); ++i)
        {
            const b2Body *b = bodies_[i];
            BodyState &s = out.bodies[i];
            if (!b)
            {
                if (which != Bodies::All)
                    continue;
                const BodyState &was = start_.bodies[i];
                const b2Vec2 &centre = geometry_.movableCentre(i - robotBodies_);
                OutOfReachMemo &m = memo[i];
                if (!m.valid || !sameBits(m.in, was) || std::memcmp(&m.centre, &centre, sizeof centre) != 0)
                {
                    m.in = was;
                    m.centre = centre;
                    m.out = outOfReach(was, centre);
                    m.valid = true;
                    m.same = sameBits(m.out, was);
                }
                s = m.out;
                if (changed && !m.same)
                    changed->push_back(i - robotBodies_);
                continue;
            }
            if (changed && i >= robotBodies_)
                changed->push_back(i - robotBodies_);
            s.pose.x = b->GetPosition().x;
            s.pose.y = b->GetPosition().y;
            s.pose.theta = wrapAngle(static_cast<double>(b->GetAngle()));
            s.vx = b->GetLinearVelocity().x;
            s.vy = b->GetLinearVelocity().y;
            s.w = b->GetAngularVelocity();
        }
    }
}  // namespace kpmp
