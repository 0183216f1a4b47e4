#include "robustness/drawn_world.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/random.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        /// The quantities one body's draws are of, in the order its stream gives them.
        enum Slot : std::uint64_t
        {
            kMass,
            kFriction,
            kOffsetX,
            kOffsetY,
            kOffsetHeading,
        };

        std::uint64_t bodyKey(std::uint32_t seed, std::uint64_t body)
        {
            return splitmix64(static_cast<std::uint64_t>(seed) << 32 | body);
        }

        /// Where each draw of a body falls in its distribution, a number in [0, 1): uniform and
        /// independent, or (stratified over `strata` worlds) in world `sample`'s own stratum,
        /// each of the strata taken by exactly one world (a Latin hypercube per quantity).
        class Units
        {
        public:
            Units(std::uint32_t seed, std::uint64_t sample, std::uint64_t body, std::size_t strata)
              : stream_(splitmix64(bodyKey(seed, body) ^ sample)), seed_(seed), sample_(sample), body_(body),
                strata_(strata)
            {
            }
            double next(Slot slot)
            {
                const double u = stream_.uniform01();
                if (strata_ == 0)
                    return u;
                // The strata's order for this body and quantity: the same permutation for every world.
                RandomStream order(splitmix64(bodyKey(seed_, body_) ^ (0xA5A5A5A500000000ull | slot)));
                std::vector<std::size_t> perm(strata_);
                std::iota(perm.begin(), perm.end(), std::size_t{0});
                for (std::size_t i = strata_ - 1; i > 0; --i)
                    std::swap(perm[i], perm[static_cast<std::size_t>(order.uniform01() * static_cast<double>(i + 1))]);
                return (static_cast<double>(perm[sample_ % strata_]) + u) / static_cast<double>(strata_);
            }

        private:
            RandomStream stream_;
            std::uint32_t seed_;
            std::uint64_t sample_, body_;
            std::size_t strata_;
        };

        /// A value of a quantity in [lo, hi] drawn from `s` about `nominal`, at `u` of its distribution
        /// (a Gaussian is truncated to [lo, hi]: the draws outside it are not the quantity's).
        double drawValue(const Spread &s, double nominal, double lo, double hi, double u)
        {
            switch (s.kind)
            {
            case Spread::Kind::None:
                break;
            case Spread::Kind::Uniform:
            {
                const double v = s.low + (s.high - s.low) * u;
                return std::clamp(s.relative ? nominal * v : v, lo, hi);
            }
            case Spread::Kind::Gaussian:
            {
                const double sd = s.relative ? s.low * nominal : s.low;
                if (!(sd > 0.0))
                    return nominal;
                const double a = normalCdf((lo - nominal) / sd), b = normalCdf((hi - nominal) / sd);
                return std::clamp(nominal + sd * normalQuantile(a + (b - a) * u), lo, hi);
            }
            }
            return nominal;
        }

        /// An offset drawn from a pose spread at `u` of its distribution (0 without one).
        double drawOffset(const Spread &s, double u)
        {
            switch (s.kind)
            {
            case Spread::Kind::Uniform:
                return s.low + (s.high - s.low) * u;
            case Spread::Kind::Gaussian:
                return s.low * normalQuantile(u);
            case Spread::Kind::None:
                break;
            }
            return 0.0;
        }

        void drawBody(const BodyUncertainty &b, double &mass, double &friction, Pose &pose, Units units)
        {
            // One unit per quantity, whether it is spread or not: a spread added to one quantity
            // leaves the others' draws as they were.
            const double um = units.next(kMass), uf = units.next(kFriction), ux = units.next(kOffsetX),
                         uy = units.next(kOffsetY), uh = units.next(kOffsetHeading);
            mass = drawValue(b.mass, mass, 1e-3, limits::kMaxMass, um);
            friction = drawValue(b.groundFriction, friction, 0.0, limits::kMaxFriction, uf);
            pose.x += drawOffset(b.position, ux);
            pose.y += drawOffset(b.position, uy);
            pose.theta = std::remainder(pose.theta + drawOffset(b.heading, uh), 2.0 * M_PI);
        }
    }  // namespace

    void drawScene(Scene &scene, std::uint32_t seed, std::uint64_t sample, std::size_t strata)
    {
        // Body 0 is the robot, body i + 1 movable object i.
        if (scene.robot.uncertainty.any())
            drawBody(scene.robot.uncertainty, scene.robot.mass, scene.robot.groundFriction, scene.robot.start,
                     Units(seed, sample, 0, strata));
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            MovableObject &m = scene.movable[i];
            if (m.uncertainty.any())
                drawBody(m.uncertainty, m.mass, m.groundFriction, m.pose, Units(seed, sample, i + 1, strata));
        }
    }

    std::unique_ptr<DrawnWorld> drawWorld(const Scene &nominal, std::uint32_t seed, std::uint64_t sample,
                                          std::size_t strata)
    {
        auto w = std::make_unique<DrawnWorld>();
        w->scene = nominal;
        drawScene(w->scene, seed, sample, strata);
        w->geometry = std::make_unique<SceneGeometry>(w->scene);
        w->settled = settleStart(w->scene, *w->geometry);
        w->start = startWorldState(w->scene, w->geometry->robot());
        return w;
    }

    ParticleWorld particleWorld(const DrawnWorld &world)
    {
        return {&world.scene, world.geometry.get(), world.start, !world.scene.robot.uncertainty.any()};
    }
}  // namespace kpmp
