#pragma once
// The best path so far of a search that has not reached its goal: the
// planner's tree walked back from the state nearest the goal to the root,
// as the controls of its motions (what a sliced query's best() returns).
#include <ompl/base/Planner.h>

#include "paths/solution.hpp"
#include "planning/problem.hpp"

namespace kpmp
{
    /// The controls from the tree's root to its state nearest the goal (by the goal's
    /// distance); empty when the tree holds no motion, or the planner's tree data has
    /// no controls on its edges.
    std::vector<Segment> treePathNearestGoal(const Problem &problem, const ompl::base::Planner &planner,
                                             const ompl::base::ProblemDefinitionPtr &pdef);
}  // namespace kpmp
