#include "app/drawn_world.hpp"

#include <algorithm>
#include <cmath>

#include "core/random.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        /// A Gaussian draw of a mass or friction outside its range is drawn again, this often at most.
        constexpr int kRedraws = 64;

        /// A value of a quantity in [lo, hi] drawn from `s` about `nominal`.
        double drawValue(const Spread &s, double nominal, double lo, double hi, RandomStream &r)
        {
            double v = nominal;
            switch (s.kind)
            {
            case Spread::Kind::None:
                return nominal;
            case Spread::Kind::Uniform:
                v = s.relative ? nominal * r.uniform(s.low, s.high) : r.uniform(s.low, s.high);
                break;
            case Spread::Kind::Gaussian:
            {
                const double sd = s.relative ? s.low * nominal : s.low;
                for (int k = 0; k < kRedraws; ++k)
                {
                    v = nominal + sd * r.gaussian();
                    if (v >= lo && v <= hi)
                        break;
                }
                break;
            }
            }
            return std::clamp(v, lo, hi);
        }

        /// An offset drawn from a pose spread (0 without one).
        double drawOffset(const Spread &s, RandomStream &r)
        {
            switch (s.kind)
            {
            case Spread::Kind::Uniform:
                return r.uniform(s.low, s.high);
            case Spread::Kind::Gaussian:
                return s.low * r.gaussian();
            case Spread::Kind::None:
                break;
            }
            return 0.0;
        }

        /// One body's stream: its draws come in one order, mass, friction, x, y, heading.
        RandomStream streamOf(std::uint32_t seed, std::uint64_t sample, std::uint64_t body)
        {
            return RandomStream(splitmix64(splitmix64(static_cast<std::uint64_t>(seed) << 32 | body) ^ sample));
        }

        void drawBody(const BodyUncertainty &u, double &mass, double &friction, Pose &pose, RandomStream r)
        {
            mass = drawValue(u.mass, mass, 1e-3, limits::kMaxMass, r);
            friction = drawValue(u.groundFriction, friction, 0.0, limits::kMaxFriction, r);
            pose.x += drawOffset(u.position, r);
            pose.y += drawOffset(u.position, r);
            pose.theta = std::remainder(pose.theta + drawOffset(u.heading, r), 2.0 * M_PI);
        }
    }  // namespace

    void drawScene(Scene &scene, std::uint32_t seed, std::uint64_t sample)
    {
        // Body 0 is the robot, body i + 1 movable object i.
        if (scene.robot.uncertainty.any())
            drawBody(scene.robot.uncertainty, scene.robot.mass, scene.robot.groundFriction, scene.robot.start,
                     streamOf(seed, sample, 0));
        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            MovableObject &m = scene.movable[i];
            if (m.uncertainty.any())
                drawBody(m.uncertainty, m.mass, m.groundFriction, m.pose, streamOf(seed, sample, i + 1));
        }
    }

    std::unique_ptr<DrawnWorld> drawWorld(const Scene &nominal, std::uint32_t seed, std::uint64_t sample)
    {
        auto w = std::make_unique<DrawnWorld>();
        w->scene = nominal;
        drawScene(w->scene, seed, sample);
        w->geometry = std::make_unique<SceneGeometry>(w->scene);
        w->settled = settleStart(w->scene, *w->geometry);
        w->start = startWorldState(w->scene, w->geometry->robot());
        return w;
    }
}  // namespace kpmp
