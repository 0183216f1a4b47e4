#pragma once
// What a scene says it does not know exactly: per object and for the robot, how
// its mass, ground friction and start pose may differ from the values it gives
// (docs/scene-format.md, "Uncertainty"). None by default: a scene without an
// "uncertainty" block describes one world. Read by scene/uncertainty_json.hpp,
// drawn from by robustness/drawn_world.hpp.
#include <vector>

namespace kpmp
{
    /// How one quantity may differ from its nominal value.
    struct Spread
    {
        enum class Kind
        {
            None,      ///< exactly the nominal value
            Uniform,   ///< uniform in [low, high]
            Gaussian,  ///< Gaussian about the nominal value, standard deviation `low`
        } kind = Kind::None;
        double low = 0.0, high = 0.0;
        /// Mass and friction: `low` and `high` are factors of the nominal value (uniform), or
        /// the standard deviation is a share of it (Gaussian). Poses: always offsets.
        bool relative = false;

        bool given() const
        {
            return kind != Kind::None;
        }
    };

    /// One body's spreads. A position spread is drawn for x and y apart; heading in rad.
    struct BodyUncertainty
    {
        Spread mass, groundFriction, position, heading;

        bool any() const
        {
            return mass.given() || groundFriction.given() || position.given() || heading.given();
        }
    };

    struct Uncertainty
    {
        BodyUncertainty robot;
        std::vector<BodyUncertainty> objects;  ///< one per movable object (the scene-wide default merged in)

        bool any() const
        {
            if (robot.any())
                return true;
            for (const BodyUncertainty &o : objects)
                if (o.any())
                    return true;
            return false;
        }
    };
}  // namespace kpmp
