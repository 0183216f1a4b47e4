#pragma once
// The figures of a path that the paper argues with, computed from its replay
// (docs/metrics.md defines each). One function, so the figures before and
// after shortcutting, the C ABI, the JSON and the bench all mean the same.
#include <cstddef>

namespace kpmp
{
    struct Replay;

    struct PathFigures
    {
        double power = 0.0;            ///< P: sum over steps of |f.d| / dt (|tau.omega| per motor), W (paper, eq. power)
        double energy = 0.0;           ///< sum over steps of |f.d| (|tau.omega| dt per motor), J
        double duration = 0.0;         ///< s
        std::size_t steps = 0;         ///< propagation steps
        double meanPower = 0.0;        ///< energy / duration, W (0 for an empty path)
        double peakStepPower = 0.0;    ///< the largest step power, W
        double objectTravel = 0.0;     ///< distance the objects' centres travel, summed over the objects, m
        double peakObjectSpeed = 0.0;  ///< largest linear speed of any object after any Box2D step, m/s
        double contactTime = 0.0;      ///< time the robot touches an object, s
    };

    PathFigures pathFigures(const Replay &replay);
}  // namespace kpmp
