#include "world/sleepers.hpp"

#include "physics/shapes.hpp"
#include "robot/robot_model.hpp"

namespace kpmp
{
    long Sleepers::objectOf(b2Body *body)
    {
        const uintptr_t data = body->GetUserData().pointer;
        return (data & kTagBits) == kObjectBodyTag ? static_cast<long>(data >> 2) : -1;
    }

    template <typename Visit>
    void Sleepers::spreadThroughTouching(b2Body *from, Visit visit)
    {
        // `visit(object, body)` says whether to go on from that object's body.
        stack_.clear();
        stack_.push_back(from);
        while (!stack_.empty())
        {
            b2Body *body = stack_.back();
            stack_.pop_back();
            for (b2ContactEdge *e = body->GetContactList(); e; e = e->next)
            {
                const long o = objectOf(e->other);
                if (o >= 0 && e->contact->IsTouching() && visit(static_cast<std::size_t>(o), e->other))
                    stack_.push_back(e->other);
            }
        }
    }

    std::size_t Sleepers::putToSleep(const std::vector<b2Body *> &bodies, const std::vector<std::size_t> &built,
                                     std::size_t robotBodies, const WorldState &start)
    {
        slept_.assign(bodies.size() - robotBodies, kAwake);
        for (std::size_t b : built)
        {
            if (b < robotBodies)
                continue;
            const BodyState &was = start.bodies[b];
            b2Body *body = bodies[b];
            const b2Vec2 v = body->GetLinearVelocity();
            if (was.vx != 0.0 || was.vy != 0.0 || was.w != 0.0 || v.x != 0.0f || v.y != 0.0f ||
                body->GetAngularVelocity() != 0.0f)
                continue;
            // Where Box2D built its centre of mass and angle: a body pressed apart has left them.
            const b2Vec2 centre = b2Mul(toB2Transform(was.pose), body->GetLocalCenter());
            const b2Vec2 now = body->GetWorldCenter();
            if (now.x != centre.x || now.y != centre.y || body->GetAngle() != static_cast<float>(was.pose.theta))
                continue;
            slept_[b - robotBodies] = kAsleep;
        }
        // A touching contact with the robot, a moving object or one pressed apart keeps the
        // candidate awake, and so, through their touching contacts, the candidates it rests
        // against: else an island would grow from one of them asleep.
        for (std::size_t b : built)
        {
            if (b < robotBodies || slept_[b - robotBodies] != kAsleep)
                continue;
            bool touchesAwake = false;
            for (b2ContactEdge *e = bodies[b]->GetContactList(); e && !touchesAwake; e = e->next)
            {
                const long o = objectOf(e->other);
                touchesAwake = e->contact->IsTouching() && e->other->GetType() != b2_staticBody &&
                               (o < 0 || slept_[static_cast<std::size_t>(o)] == kAwake);
            }
            if (!touchesAwake)
                continue;
            slept_[b - robotBodies] = kAwake;
            spreadThroughTouching(bodies[b], [&](std::size_t o, b2Body *) {
                if (slept_[o] != kAsleep)
                    return false;
                slept_[o] = kAwake;
                return true;
            });
        }
        std::size_t count = 0;
        for (std::size_t b : built)
            if (b >= robotBodies && slept_[b - robotBodies] == kAsleep)
            {
                bodies[b]->SetAwake(false);
                ++count;
            }
        return count;
    }

    void Sleepers::BeginContact(b2Contact *contact)
    {
        if (slept_.empty())
            return;
        for (b2Body *body : {contact->GetFixtureA()->GetBody(), contact->GetFixtureB()->GetBody()})
        {
            // Box2D has just woken it (a sensor's contact would not have: kpmp makes none).
            const long o = objectOf(body);
            if (o < 0 || slept_[static_cast<std::size_t>(o)] != kAsleep || !body->IsAwake())
                continue;
            spreadThroughTouching(body, [&](std::size_t other, b2Body *b) {
                if (slept_[other] != kAsleep || b->IsAwake())
                    return false;
                b->SetAwake(true);
                return true;
            });
        }
    }
}  // namespace kpmp
