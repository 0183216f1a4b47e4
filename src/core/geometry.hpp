#pragma once
// Plain 2-D value types shared by the scene, the knowledge and the planner.
#include <cmath>

namespace kpmp
{
    struct Vec2
    {
        double x = 0.0, y = 0.0;
    };

    struct Pose
    {
        double x = 0.0, y = 0.0, theta = 0.0;
    };

    /// A body's velocity: linear (m/s) and angular (rad/s).
    struct Twist
    {
        double vx = 0.0, vy = 0.0, w = 0.0;
        bool atRest() const
        {
            return vx == 0.0 && vy == 0.0 && w == 0.0;
        }
    };

    inline Vec2 operator+(Vec2 a, Vec2 b)
    {
        return {a.x + b.x, a.y + b.y};
    }
    inline Vec2 operator-(Vec2 a, Vec2 b)
    {
        return {a.x - b.x, a.y - b.y};
    }
    inline Vec2 operator*(double s, Vec2 a)
    {
        return {s * a.x, s * a.y};
    }
    inline double dot(Vec2 a, Vec2 b)
    {
        return a.x * b.x + a.y * b.y;
    }
    inline double cross(Vec2 a, Vec2 b)
    {
        return a.x * b.y - a.y * b.x;
    }
    inline double length(Vec2 a)
    {
        return std::sqrt(dot(a, a));
    }

    /// Point `local` of a body at `pose`, in world coordinates.
    inline Vec2 toWorld(const Pose &pose, Vec2 local)
    {
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        return {pose.x + c * local.x - s * local.y, pose.y + s * local.x + c * local.y};
    }
    /// World point `world` in the frame of a body at `pose`.
    inline Vec2 toLocal(const Pose &pose, Vec2 world)
    {
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        const Vec2 d{world.x - pose.x, world.y - pose.y};
        return {c * d.x + s * d.y, -s * d.x + c * d.y};
    }
    inline Vec2 rotate(double angle, Vec2 v)
    {
        const double c = std::cos(angle), s = std::sin(angle);
        return {c * v.x - s * v.y, s * v.x + c * v.y};
    }

    /// A heading a user gives (a scene file's, a live state's), in [-pi, pi): std::remainder(a, 2 pi)
    /// with pi read as -pi, the same direction. OMPL's SO2 space holds [-pi, pi): a start facing
    /// exactly west was out of its bounds, and refused as an invalid start.
    inline double userHeading(double a)
    {
        const double h = std::remainder(a, 2.0 * M_PI);
        return h == M_PI ? -M_PI : h;
    }

    /// An angle in [-pi, pi]: std::remainder(a, 2 pi), to the bit, without its cost where `a`
    /// already lies there (remainder returns such an angle itself: the quotient rounds to 0).
    inline double wrapAngle(double a)
    {
        return std::fabs(a) <= M_PI ? a : std::remainder(a, 2.0 * M_PI);
    }
}  // namespace kpmp
