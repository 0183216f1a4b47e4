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

    std::size_t Sleepers::putToSleep(const std::vector<b2Body *> &bodies, const std::vector<std::size_t> &built,
                                     std::size_t robotBodies, const WorldState &start)
    {
        // 0: not a candidate, 1: a candidate, 2: a candidate that a non-sleeper touches (directly
        // or through other candidates): it stays awake, or an island would grow from it asleep.
        slept_.assign(bodies.size() - robotBodies, 0);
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
            slept_[b - robotBodies] = 1;
        }
        // A touching contact with the robot, a moving object or one pressed apart keeps the
        // candidate awake, and so, through their touching contacts, the candidates it rests against.
        stack_.clear();
        for (std::size_t b : built)
        {
            if (b < robotBodies || slept_[b - robotBodies] != 1)
                continue;
            for (b2ContactEdge *e = bodies[b]->GetContactList(); e; e = e->next)
            {
                if (!e->contact->IsTouching() || e->other->GetType() == b2_staticBody)
                    continue;
                const long o = objectOf(e->other);
                if (o < 0 || slept_[static_cast<std::size_t>(o)] == 0)
                {
                    slept_[b - robotBodies] = 2;
                    stack_.push_back(bodies[b]);
                    break;
                }
            }
        }
        while (!stack_.empty())
        {
            b2Body *body = stack_.back();
            stack_.pop_back();
            for (b2ContactEdge *e = body->GetContactList(); e; e = e->next)
            {
                const long o = objectOf(e->other);
                if (o >= 0 && e->contact->IsTouching() && slept_[static_cast<std::size_t>(o)] == 1)
                {
                    slept_[static_cast<std::size_t>(o)] = 2;
                    stack_.push_back(e->other);
                }
            }
        }
        std::size_t count = 0;
        for (std::size_t b : built)
            if (b >= robotBodies && slept_[b - robotBodies] == 1)
            {
                bodies[b]->SetAwake(false);
                ++count;
            }
            else if (b >= robotBodies)
                slept_[b - robotBodies] = 0;
        return count;
    }

    void Sleepers::wakeRestingAgainst(b2Body *body)
    {
        stack_.clear();
        stack_.push_back(body);
        while (!stack_.empty())
        {
            b2Body *b = stack_.back();
            stack_.pop_back();
            for (b2ContactEdge *e = b->GetContactList(); e; e = e->next)
            {
                const long o = objectOf(e->other);
                if (o >= 0 && slept_[static_cast<std::size_t>(o)] && e->contact->IsTouching() && !e->other->IsAwake())
                {
                    e->other->SetAwake(true);
                    stack_.push_back(e->other);
                }
            }
        }
    }

    void Sleepers::BeginContact(b2Contact *contact)
    {
        if (slept_.empty())
            return;
        for (b2Body *body : {contact->GetFixtureA()->GetBody(), contact->GetFixtureB()->GetBody()})
        {
            // Box2D has just woken it (a sensor's contact would not have: kpmp makes none).
            const long o = objectOf(body);
            if (o >= 0 && slept_[static_cast<std::size_t>(o)] && body->IsAwake())
                wakeRestingAgainst(body);
        }
    }
}  // namespace kpmp
