#pragma once
// A planning result as the C ABI hands it out: metrics, the path per
// propagation step (replayed in fresh worlds), and the controls.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "paths/path_figures.hpp"
#include "knowledge/reasoner.hpp"
#include "physics/goal_pose.hpp"
#include "physics/world_state.hpp"
#include "robot/robot_model.hpp"

namespace kpmp
{
    struct StepRecord
    {
        Actuation actuation;  ///< the tool force (disc, arm) and torques (car, arm)
        double duration = 0.0;  ///< s
        Kappa kappa;         ///< the reasoning's verdict at the step's start
        double power = 0.0;  ///< |f.d| / dt, W
        double work = 0.0;   ///< |f.d|, J
        double peakObjectSpeed = 0.0;  ///< largest object speed after any of the step's Box2D steps, m/s
        double contactTime = 0.0;      ///< of the step's time, how long the robot touched an object, s
        bool forbiddenOnTheWay = false;  ///< it broke a rule part-way and stopped there (step.hpp)
    };

    struct Segment  ///< one control of the path, held for `steps` propagation steps
    {
        std::vector<double> control;  ///< normalised, as the robot model reads it
        unsigned steps = 0;
    };

    struct Solution
    {
        std::string scene, planner;
        kpmp_mode mode = KPMP_MODE_KAPPA;
        std::uint32_t seed = 0;
        bool solved = false;       ///< the path reaches the goal (the same as exact)
        bool exact = false;
        bool approximate = false;  ///< a path was returned that ends short of the goal (goalDistance says how far)
        kpmp_query_end end = KPMP_QUERY_END_NONE;  ///< why the search ended
        double goalDistance = 0.0;
        /// With objects to place: how each ends up at the path's end (goal.place's order).
        std::vector<PlaceOutcome> placed;
        double planningTime = 0.0;
        PathFigures figures;  ///< the final path's
        bool replayOk = false, pathCheckOk = false;
        double replayMaxError = 0.0;
        std::size_t treeStates = 0, propagations = 0;
        std::size_t treeBytes = 0;  ///< what the tree's states held at the end (PushStateSpace::treeBytes)
        /// Propagation steps while planning by where they started: free space, near an mRegion, in contact.
        std::size_t propagationsMove = 0, propagationsInteraction = 0, propagationsContact = 0;
        PathFigures before;  ///< the path's figures as the planner found it, before shortcutting
        kpmp_shortcut_cost shortcutCost = KPMP_SHORTCUT_DURATION;  ///< what shortcutting lowered
        /// Robust planning (robust.particles K > 0): K, the share p asked for, and of the K + 1
        /// planning worlds (the nominal one and the drawn ones) the share in which the returned path
        /// reaches the goal keeping the rules, played as kpmp robustness plays a plan; and how many
        /// states the search met whose drawn worlds were unknown (0 when all is well).
        std::size_t robustParticles = 0;
        double robustShare = 0.0, robustPlannedShare = 0.0;
        std::size_t robustUnknownStates = 0;
        std::size_t shortcutEdits = 0, shortcutSteps = 0;  ///< edits kept, propagation steps re-simulated
        double shortcutTime = 0.0;                         ///< s spent shortcutting
        std::vector<Segment> segments;
        std::vector<WorldState> states;  ///< steps.size() + 1 states
        std::vector<StepRecord> steps;
        std::vector<std::string> objectNames;
        /// The search tree projected on the workspace: the tool's position at
        /// both ends of every edge (x0, y0, x1, y1).
        std::vector<std::array<double, 4>> treeEdges;
    };
}  // namespace kpmp
