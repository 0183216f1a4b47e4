#include "paths/path_figures.hpp"

#include <algorithm>
#include <cmath>

#include "paths/replay.hpp"

namespace kpmp
{
    PathFigures pathFigures(const Replay &r)
    {
        PathFigures f;
        f.steps = r.steps.size();
        for (const StepRecord &s : r.steps)
        {
            f.power += s.power;
            f.energy += std::fabs(s.work);
            f.duration += s.duration;
            f.peakStepPower = std::max(f.peakStepPower, s.power);
            f.peakObjectSpeed = std::max(f.peakObjectSpeed, s.peakObjectSpeed);
            f.contactTime += s.contactTime;
        }
        f.meanPower = f.duration > 0.0 ? f.energy / f.duration : 0.0;
        // Sampled at the propagation steps' ends: a push turns little within one.
        for (std::size_t t = 1; t < r.states.size(); ++t)
        {
            const WorldState &a = r.states[t - 1], &b = r.states[t];
            for (std::size_t i = 0; i < b.objectCount(); ++i)
                f.objectTravel += std::hypot(b.object(i).pose.x - a.object(i).pose.x,
                                             b.object(i).pose.y - a.object(i).pose.y);
        }
        return f;
    }
}  // namespace kpmp
