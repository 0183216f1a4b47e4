// Several objects to place, one search each (the planner parameter place_stages = 1): search k
// starts from the state search k - 1 left and asks for the first k objects of goal.place in
// their places (the earlier ones must stay, and the tool's goal comes with the last). Its
// knowledge sees the whole goal (Goal::placeRequired): a push on an object placed later is
// steered and judged in each stage as in the scene, which the joined path is replayed in. The
// searches' controls, joined, are one path of the scene itself: replayed from its start and
// judged as any solve's path, so a stage's start that its derived scene settled differently
// shows as a path that does not reach the goal, never as a false success.
#include <algorithm>
#include <chrono>

#include "loading/live_state.hpp"
#include "session/planner_session.hpp"
#include "physics/goal_pose.hpp"

namespace kpmp
{
    Solution PlannerSession::solveInStages()
    {
        const WorkingClock solving = startClock();
        const Goal &goal = scene_->scene.goal;
        Solution out;
        out.scene = scene_->scene.name;
        out.planner = settings_.planner;
        out.mode = settings_.mode;
        out.seed = settings_.seed;
        for (const MovableObject &m : scene_->scene.movable)
            out.objectNames.push_back(m.name);

        LiveState state = startState(scene_);
        bool reached = true, checked = true;
        for (std::size_t k = 1; k <= goal.place.size(); ++k)
        {
            Goal stageGoal = goal;
            stageGoal.placeRequired = k;
            stageGoal.forTool = goal.forTool && k == goal.place.size();
            // Steered by this scene's routes: its joined path is replayed here.
            const std::shared_ptr<const LoadedScene> stageScene =
                deriveScene(state, stageGoal, scene_->reasoner->sharedRoutes());

            PlannerSettings st = settings_;
            st.parameters.erase("place_stages");
            st.shortcutBudget = -1;  // the joined path is shortcut once, at the end
            st.timeLimit = settings_.timeLimit - seconds(solving);
            if (settings_.maxPropagations > 0)
                st.maxPropagations = settings_.maxPropagations - std::min(settings_.maxPropagations, out.propagations);
            if (st.timeLimit <= 0.0 || (settings_.maxPropagations > 0 && st.maxPropagations == 0) ||
                cancel_.load())
            {
                reached = false;
                break;
            }
            PlannerSession stage(stageScene, st);
            stage.parentCancel_ = &cancel_;
            const Solution s = stage.solve();
            out.propagations += s.propagations;
            out.propagationsMove += s.propagationsMove;
            out.propagationsInteraction += s.propagationsInteraction;
            out.propagationsContact += s.propagationsContact;
            out.treeStates += s.treeStates;
            out.seed = s.seed;
            out.segments.insert(out.segments.end(), s.segments.begin(), s.segments.end());
            checked = checked && s.pathCheckOk;
            if (!s.solved)
            {
                reached = false;
                break;
            }
            state = stateOf(stageScene, s.states.back());
        }

        out.planningTime = seconds(solving);
        out.exact = reached;
        out.approximate = !reached;
        out.pathCheckOk = checked;
        judgePath(out, {}, out.exact);
        if (out.exact && !goalReached(goal, out.states.back()))
        {
            // The joined path, replayed from the start, misses: reported as the approximate path it is.
            out.exact = false;
            out.approximate = true;
            out.replayOk = replayVerdict(out);
        }
        out.solved = out.exact;
        shortcut(out);
        return out;
    }
}  // namespace kpmp
