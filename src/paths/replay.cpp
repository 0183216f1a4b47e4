#include "paths/replay.hpp"

#include <algorithm>
#include <cmath>

#include "planning/step.hpp"

namespace kpmp
{
    Replay replayPath(const LoadedScene &ls, kpmp_mode mode, const std::vector<Segment> &segments)
    {
        // The sampler seed does not matter: a replay samples nothing.
        const Problem problem(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 1, 1);
        return replayPath(problem, segments);
    }

    Replay replayPath(const Problem &problem, const std::vector<Segment> &segments, bool fullWorld,
                      const WorldState *from)
    {
        const Physics &physics = problem.scene().physics;
        Replay r;
        WorldState w;
        if (from)
            w = *from;
        else
            problem.startState(w);
        problem.space().settle(w);  // the start as the planner's tree holds it
        r.states.push_back(w);
        for (const Segment &seg : segments)
        {
            for (unsigned k = 0; k < seg.steps; ++k)
            {
                const StepOutcome out = step(problem, r.states.back(), seg.control.data(), physics.stepsPerPropagation,
                                             w, {true, true, true, fullWorld});
                StepRecord rec;
                rec.actuation = out.decision.actuation;
                rec.kappa = out.decision.kappa;
                if (problem.mode() != KPMP_MODE_KAPPA)
                {
                    // The baselines do not reason, but a trace still says what the tool touches.
                    const double tol = problem.scene().physics.contactTolerance;
                    for (std::size_t i = 0; i < problem.scene().movable.size() && rec.kappa.contactObject < 0; ++i)
                        if (problem.reasoner().robotGap(r.states.back(), i, tol) <= tol)
                            rec.kappa.contactObject = static_cast<int>(i);
                }
                rec.duration = physics.propagationStep() * out.decision.hold;
                rec.power = out.power;
                rec.work = rec.power * rec.duration;
                rec.peakObjectSpeed = out.watch.peakObjectSpeed;
                rec.contactTime = out.watch.contactSteps * physics.timeStep;
                rec.forbiddenOnTheWay = out.forbiddenOnTheWay;
                r.steps.push_back(std::move(rec));
                r.states.push_back(w);
            }
            r.segmentEnds.push_back(r.states.size() - 1);
        }
        return r;
    }

    double fullWorldDeviation(const Problem &problem, const std::vector<Segment> &segments, const Replay &r)
    {
        const int boxSteps = problem.scene().physics.stepsPerPropagation;
        double worst = 0.0;
        std::size_t k = 0;
        WorldState full;
        for (const Segment &seg : segments)
            for (unsigned s = 0; s < seg.steps && k + 1 < r.states.size(); ++s, ++k)
            {
                StepExtras extras;
                extras.settle = true;
                extras.fullWorld = true;
                step(problem, r.states[k], seg.control.data(), boxSteps, full, extras);
                worst = std::max(worst, stateDeviation(full, r.states[k + 1]));
            }
        return worst;
    }

    double stateDeviation(const WorldState &a, const WorldState &b)
    {
        double worst = a.bodies.size() == b.bodies.size() ? 0.0 : INFINITY;
        for (std::size_t i = 0; i < std::min(a.bodies.size(), b.bodies.size()); ++i)
        {
            const BodyState &p = a.bodies[i], &q = b.bodies[i];
            worst = std::max({worst, std::fabs(p.pose.x - q.pose.x), std::fabs(p.pose.y - q.pose.y),
                              std::fabs(std::remainder(p.pose.theta - q.pose.theta, 2.0 * M_PI)),
                              std::fabs(p.vx - q.vx), std::fabs(p.vy - q.vy), std::fabs(p.w - q.w)});
        }
        return worst;
    }
}  // namespace kpmp
