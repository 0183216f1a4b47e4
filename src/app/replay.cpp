#include "app/replay.hpp"

#include <algorithm>
#include <cmath>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning/problem.hpp"

namespace oc = ompl::control;

namespace kpmp
{
    Replay replayPath(const LoadedScene &ls, kpmp_mode mode, const std::vector<Segment> &segments)
    {
        // The sampler seed does not matter: a replay samples nothing.
        Problem problem(ls.scene, *ls.geometry, ls.knowledge, mode, 1, 1, 1);
        const oc::SpaceInformationPtr &si = problem.si();
        const double dt = si->getPropagationStepSize();
        Replay r;
        WorldState w;
        problem.startState(w);
        r.states.push_back(w);

        ompl::base::State *from = si->allocState();
        ompl::base::State *to = si->allocState();
        oc::Control *control = si->allocControl();
        problem.space().write(w, from);
        for (const Segment &seg : segments)
        {
            double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
            std::copy(seg.control.begin(), seg.control.end(), u);
            for (unsigned k = 0; k < seg.steps; ++k)
            {
                const WorldState &before = r.states.back();
                StepRecord rec;
                const StepDecision d = problem.decide(before, control);
                rec.actuation = d.actuation;
                rec.kappa = d.kappa;
                rec.duration = dt;
                si->getStatePropagator()->propagate(from, control, dt, to);
                problem.space().read(to, w);
                rec.power = problem.robot().stepPower(before, w, d.actuation, dt);
                rec.work = rec.power * dt;
                r.steps.push_back(rec);
                r.states.push_back(w);
                std::swap(from, to);
            }
            r.segmentEnds.push_back(r.states.size() - 1);
        }
        si->freeState(from);
        si->freeState(to);
        si->freeControl(control);
        return r;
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
