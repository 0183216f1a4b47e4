#pragma once
// Body mass, and top-down friction against the floor: a b2FrictionJoint from the static
// ground body, max force mu*m*g and max torque mu*m*g*r with r = sqrt(2 I / m),
// the torque an evenly loaded contact patch resists with.
#include <algorithm>
#include <cmath>

#include <box2d/box2d.h>

namespace kpmp
{
    /// Gives a body (made with unit density) exactly `mass`; its inertia scales with it.
    inline void setExactMass(b2Body *body, double mass)
    {
        b2MassData md;
        body->GetMassData(&md);
        const float scale = static_cast<float>(mass) / md.mass;
        md.mass = static_cast<float>(mass);
        md.I *= scale;
        body->SetMassData(&md);
    }

    inline void addFloorFriction(b2World &world, b2Body *ground, b2Body *body, double mu, double gravity)
    {
        b2FrictionJointDef jd;
        jd.Initialize(ground, body, body->GetWorldCenter());
        jd.maxForce = static_cast<float>(mu * body->GetMass() * gravity);
        const float centroidalI = body->GetInertia() - body->GetMass() * body->GetLocalCenter().LengthSquared();
        jd.maxTorque = jd.maxForce * std::sqrt(2.0f * std::max(centroidalI, 0.0f) / body->GetMass());
        world.CreateJoint(&jd);
    }
}  // namespace kpmp
