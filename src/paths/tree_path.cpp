#include "paths/tree_path.hpp"

#include <cmath>
#include <limits>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kpmp
{
    std::vector<Segment> treePathNearestGoal(const Problem &problem, const ob::Planner &planner,
                                             const ob::ProblemDefinitionPtr &pdef)
    {
        oc::PlannerData data(problem.si());  // the control kind: its edges carry the motions' controls
        planner.getPlannerData(data);
        const auto *goal = pdef->getGoal()->as<ob::GoalRegion>();
        unsigned best = ob::PlannerData::INVALID_INDEX;
        double nearest = std::numeric_limits<double>::infinity();
        for (unsigned v = 0; v < data.numVertices(); ++v)
        {
            const double d = goal->distanceGoal(data.getVertex(v).getState());
            if (d < nearest)
            {
                nearest = d;
                best = v;
            }
        }
        std::vector<Segment> reversed;
        const double dt = problem.si()->getPropagationStepSize();
        std::vector<unsigned> parents;
        // A tree: every vertex but a root has one parent (bounded by the vertex count against cycles).
        for (unsigned v = best, hops = 0; v != ob::PlannerData::INVALID_INDEX && hops < data.numVertices(); ++hops)
        {
            if (data.getIncomingEdges(v, parents) == 0)
                break;
            const auto *edge = dynamic_cast<const oc::PlannerDataEdgeControl *>(&data.getEdge(parents[0], v));
            if (!edge || !edge->getControl())
                return {};
            const double *u = edge->getControl()->as<oc::RealVectorControlSpace::ControlType>()->values;
            reversed.push_back({std::vector<double>(u, u + problem.controlDimension()),
                                static_cast<unsigned>(std::lround(edge->getDuration() / dt))});
            v = parents[0];
        }
        return {reversed.rbegin(), reversed.rend()};
    }
}  // namespace kpmp
