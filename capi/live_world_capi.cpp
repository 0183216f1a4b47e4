// The C ABI of a live world: states to read and edit, goals at run time,
// scenes derived from them, queries in slices and the check of a plan's rest
// from a measured state (kpmp.h, "since 0.4"); a plan carried out closed loop (since 0.6).
#include <cmath>
#include <cstring>
#include <limits>

#include "checks/execution_check.hpp"
#include "execution/closed_loop.hpp"
#include "capi_support.hpp"

using namespace kpmp_capi;

namespace
{
    void requireFinite(double v, const std::string &name)
    {
        if (!std::isfinite(v))
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, name + ": not a finite number");
    }

    kpmp::Pose readPose(const kpmp_pose &p, const std::string &name)
    {
        requireFinite(p.x, name + "->x");
        requireFinite(p.y, name + "->y");
        requireFinite(p.theta, name + "->theta");
        if (std::fabs(p.theta) > 1000.0)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, name + "->theta: beyond +-1000 rad");
        return {p.x, p.y, kpmp::userHeading(p.theta)};  // as a scene file's heading is read
    }

    kpmp::Twist readTwist(const kpmp_twist *v, const std::string &name)
    {
        if (!v)
            return {};
        requireFinite(v->vx, name + "->vx");
        requireFinite(v->vy, name + "->vy");
        requireFinite(v->w, name + "->w");
        return {v->vx, v->vy, v->w};
    }

    kpmp::LiveObject &objectAt(kpmp_state *state, std::size_t index)
    {
        auto &objects = state->rep.objects;
        if (index >= objects.size())
            throw kpmp::Error(KPMP_E_INDEX, "index: " + std::to_string(index) + " is past the last object (" +
                                                std::to_string(objects.size()) + " objects)");
        return objects[index];
    }

    const kpmp::RobotModel &robotOf(const kpmp_state *state)
    {
        return state->rep.root->geometry->robot();
    }

    /// A caller's goal, or (NULL) the goal of the scene `state` was taken from.
    kpmp::Goal readGoal(const kpmp_goal *goal, const kpmp::LoadedScene &fallback)
    {
        if (!goal)
            return fallback.scene.goal;
        requireLayout<kpmp_goal>(goal->struct_size, "kpmp_goal");
        kpmp::Goal g;
        requireFinite(goal->x, "goal->x");
        requireFinite(goal->y, "goal->y");
        requireFinite(goal->tolerance, "goal->tolerance");
        g.position = {goal->x, goal->y};
        g.tolerance = goal->tolerance;
        if (goal->has_heading)
        {
            requireFinite(goal->heading, "goal->heading");
            requireFinite(goal->heading_tolerance, "goal->heading_tolerance");
            g.heading = goal->heading;
            g.headingTolerance = goal->heading_tolerance;
        }
        if (goal->object)
        {
            g.object = goal->object;
            if (g.object.empty() || g.object.size() > 4096)
                throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "goal->object: empty or longer than 4096 characters");
        }
        return g;
    }

    /// A caller's objects to place, beside `goal` (NULL: none for the tool).
    kpmp::Goal readPlaces(const kpmp_goal *goal, const kpmp_place *places, std::size_t count,
                          const kpmp::LoadedScene &fallback)
    {
        if (!goal && count == 0)
            return fallback.scene.goal;
        if (count > 0)
            require(places, "places");
        if (count > 4096)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "count: " + std::to_string(count) + " places, at most 4096");
        kpmp::Goal g;
        if (goal)
            g = readGoal(goal, fallback);
        else
            g.forTool = false;
        for (std::size_t k = 0; k < count; ++k)
        {
            const kpmp_place &in = places[k];
            const std::string name = "places[" + std::to_string(k) + "]";
            requireLayout<kpmp_place>(in.struct_size, "kpmp_place");
            if (!in.object || !*in.object || std::strlen(in.object) > 4096)
                throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, name + ".object: NULL, empty or longer than 4096 characters");
            requireFinite(in.x, name + ".x");
            requireFinite(in.y, name + ".y");
            requireFinite(in.tolerance, name + ".tolerance");
            kpmp::PlaceGoal p;
            p.object = in.object;
            p.position = {in.x, in.y};
            p.tolerance = in.tolerance;
            if (in.has_heading)
            {
                requireFinite(in.heading, name + ".heading");
                requireFinite(in.heading_tolerance, name + ".heading_tolerance");
                p.heading = in.heading;
                p.headingTolerance = in.heading_tolerance;
            }
            g.place.push_back(std::move(p));
        }
        return g;
    }

    kpmp_state *newState(kpmp::LiveState rep, std::shared_ptr<const kpmp::LoadedScene> from)
    {
        auto state = std::make_unique<kpmp_state>();
        state->rep = std::move(rep);
        state->from = std::move(from);
        return state.release();
    }
}  // namespace

extern "C" {

kpmp_status kpmp_state_from_scene(const kpmp_scene *scene, kpmp_state **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        *out = newState(kpmp::startState(scene->rep), scene->rep);
    });
}

kpmp_status kpmp_state_from_solution(const kpmp_solution *solution, size_t state_index, kpmp_state **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(solution, "solution");
        if (!solution->scene)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "solution: it holds no path of a scene");
        *out = newState(kpmp::stateOf(solution->scene, stateAt(solution, state_index)), solution->scene);
    });
}

kpmp_status kpmp_state_copy(const kpmp_state *state, kpmp_state **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(state, "state");
        *out = newState(state->rep, state->from);
    });
}

void kpmp_state_destroy(kpmp_state *state)
{
    delete state;
}

size_t kpmp_state_object_count(const kpmp_state *state)
{
    return state ? state->rep.objects.size() : 0;
}

size_t kpmp_state_joint_count(const kpmp_state *state)
{
    return state ? state->rep.joints.size() : 0;
}

kpmp_status kpmp_state_robot(const kpmp_state *state, kpmp_pose *pose, kpmp_twist *velocity)
{
    return guard([&] {
        require(state, "state");
        const kpmp::LiveState &s = state->rep;
        if (robotOf(state).posedByJoints())
        {
            // The tool's pose follows from the joints: build the arm's bodies to read it.
            const kpmp::WorldState w = kpmp::robotStateIn(*s.root, s);
            if (pose)
                *pose = toPose(w.robot().pose);
            if (velocity)
                *velocity = {w.robot().vx, w.robot().vy, w.robot().w};
            return;
        }
        if (pose)
            *pose = toPose(s.robotPose);
        if (velocity)
            *velocity = {s.robotVelocity.vx, s.robotVelocity.vy, s.robotVelocity.w};
    });
}

kpmp_status kpmp_state_set_robot(kpmp_state *state, const kpmp_pose *pose, const kpmp_twist *velocity)
{
    return guard([&] {
        require(state, "state");
        require(pose, "pose");
        const kpmp::RobotModel &robot = robotOf(state);
        if (robot.posedByJoints())
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT,
                              "pose: the arm's base is fixed; set its joints (kpmp_state_set_joints)");
        kpmp::Pose p = readPose(*pose, "pose");
        kpmp::Twist v = readTwist(velocity, "velocity");
        if (!robot.rotates())
        {
            if (v.w != 0.0)
                throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "velocity->w: the disc does not rotate (0 only)");
            p.theta = 0.0;
        }
        state->rep.robotPose = p;
        state->rep.robotVelocity = v;
    });
}

kpmp_status kpmp_state_joints(const kpmp_state *state, double *angles, double *rates, size_t capacity, size_t *count)
{
    return guard([&] {
        require(state, "state");
        require(count, "count");
        const kpmp::LiveState &s = state->rep;
        *count = s.joints.size();
        for (std::size_t i = 0; i < s.joints.size() && i < capacity; ++i)
        {
            if (angles)
                angles[i] = s.joints[i];
            if (rates)
                rates[i] = s.jointRates[i];
        }
    });
}

kpmp_status kpmp_state_set_joints(kpmp_state *state, const double *angles, const double *rates, size_t count)
{
    return guard([&] {
        require(state, "state");
        kpmp::LiveState &s = state->rep;
        if (count != s.joints.size())
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "count: the robot has " + std::to_string(s.joints.size()) +
                                                           " joints, not " + std::to_string(count));
        if (count > 0)
            require(angles, "angles");
        std::vector<double> q(count), dq(count, 0.0);
        for (std::size_t i = 0; i < count; ++i)
        {
            requireFinite(angles[i], "angles[" + std::to_string(i) + "]");
            q[i] = angles[i];
            if (rates)
            {
                requireFinite(rates[i], "rates[" + std::to_string(i) + "]");
                dq[i] = rates[i];
            }
        }
        s.joints = std::move(q);
        s.jointRates = std::move(dq);
    });
}

kpmp_status kpmp_state_object(const kpmp_state *state, size_t index, kpmp_pose *pose, kpmp_twist *velocity,
                              int *present)
{
    return guard([&] {
        require(state, "state");
        const kpmp::LiveObject &o = objectAt(const_cast<kpmp_state *>(state), index);
        if (pose)
            *pose = toPose(o.pose);
        if (velocity)
            *velocity = {o.velocity.vx, o.velocity.vy, o.velocity.w};
        if (present)
            *present = o.present ? 1 : 0;
    });
}

kpmp_status kpmp_state_set_object(kpmp_state *state, size_t index, const kpmp_pose *pose, const kpmp_twist *velocity)
{
    return guard([&] {
        require(state, "state");
        require(pose, "pose");
        kpmp::LiveObject &o = objectAt(state, index);
        const kpmp::Pose p = readPose(*pose, "pose");
        const kpmp::Twist v = readTwist(velocity, "velocity");
        o = {p, v, true};
    });
}

kpmp_status kpmp_state_set_present(kpmp_state *state, size_t index, int present)
{
    return guard([&] {
        require(state, "state");
        objectAt(state, index).present = present != 0;
    });
}

kpmp_status kpmp_scene_goal(const kpmp_scene *scene, kpmp_goal *out)
{
    return guard([&] {
        require(scene, "scene");
        const kpmp::Goal &g = scene->rep->scene.goal;
        if (!g.forTool)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT,
                              "scene: its goal is for objects alone (goal.place); a kpmp_goal holds a goal for the tool");
        writeResult(out, "kpmp_goal", [&](kpmp_goal &o) {
            o.x = g.position.x;
            o.y = g.position.y;
            o.tolerance = g.tolerance;
            o.has_heading = kpmp::isUnset(g.heading) ? 0 : 1;
            o.heading = o.has_heading ? g.heading : 0.0;
            o.heading_tolerance = g.headingTolerance;
            o.object = g.objectIndex >= 0 ? g.object.c_str() : nullptr;
        });
    });
}

kpmp_status kpmp_scene_derive(kpmp_scene **out, const kpmp_state *state, const kpmp_goal *goal)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(state, "state");
        auto scene = std::make_unique<kpmp_scene>();
        scene->rep = kpmp::deriveScene(state->rep, readGoal(goal, *state->from));
        *out = scene.release();
    });
}

size_t kpmp_scene_place_count(const kpmp_scene *scene)
{
    return scene ? scene->rep->scene.goal.place.size() : 0;
}

kpmp_status kpmp_scene_place(const kpmp_scene *scene, size_t index, kpmp_place *out)
{
    return guard([&] {
        require(scene, "scene");
        const auto &place = scene->rep->scene.goal.place;
        if (index >= place.size())
            throw kpmp::Error(KPMP_E_INDEX, "index: " + std::to_string(index) + " is past the last object to place (" +
                                                std::to_string(place.size()) + ")");
        const kpmp::PlaceGoal &p = place[index];
        writeResult(out, "kpmp_place", [&](kpmp_place &o) {
            o.object = p.object.c_str();
            o.x = p.position.x;
            o.y = p.position.y;
            o.tolerance = p.tolerance;
            o.has_heading = kpmp::isUnset(p.heading) ? 0 : 1;
            o.heading = o.has_heading ? p.heading : 0.0;
            o.heading_tolerance = p.headingTolerance;
        });
    });
}

kpmp_status kpmp_scene_derive_places(kpmp_scene **out, const kpmp_state *state, const kpmp_goal *goal,
                                     const kpmp_place *places, size_t count)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(state, "state");
        auto scene = std::make_unique<kpmp_scene>();
        scene->rep = kpmp::deriveScene(state->rep, readPlaces(goal, places, count, *state->from));
        *out = scene.release();
    });
}

kpmp_status kpmp_state_validate(const kpmp_state *state, const kpmp_goal *goal)
{
    return guard([&] {
        require(state, "state");
        kpmp::requireValidStart(*kpmp::deriveScene(state->rep, readGoal(goal, *state->from)));
    });
}

kpmp_status kpmp_scene_json(const kpmp_scene *scene, char **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(scene, "scene");
        *out = copyString(kpmp::sceneFileJson(*scene->rep));
    });
}

kpmp_status kpmp_query_begin(kpmp_query **out, const kpmp_planner *planner, const kpmp_state *state,
                             const kpmp_goal *goal)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(planner, "planner");
        quietOmpl();
        const auto &base = planner->session->scene();
        std::shared_ptr<const kpmp::LoadedScene> scene = base;
        if (state)
            kpmp::requireStateOf(*base, state->rep, "state", "the planner's");
        if (state || goal)
        {
            const kpmp::LiveState from = state ? state->rep : kpmp::startState(base);
            scene = kpmp::deriveScene(from, readGoal(goal, state ? *state->from : *base));
        }
        auto query = std::make_unique<kpmp_query>();
        query->rep = std::make_unique<kpmp::SlicedQuery>(scene, planner->session->settings());
        query->scene = scene;
        *out = query.release();
    });
}

kpmp_status kpmp_query_advance(kpmp_query *query, size_t propagations, double milliseconds, kpmp_query_status *status)
{
    return guard([&] {
        require(query, "query");
        require(status, "status");
        if (std::isnan(milliseconds) || milliseconds < 0.0)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "milliseconds: must be 0 (no time bound) or positive");
        if (propagations == 0 && milliseconds == 0.0)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT,
                              "propagations, milliseconds: both 0; give a work or a time budget (kpmp_query_finish "
                              "runs to the end)");
        *status = query->rep->advance(propagations, milliseconds);
    });
}

kpmp_status kpmp_query_best(kpmp_query *query, kpmp_solution **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(query, "query");
        std::shared_ptr<const kpmp::Solution> best = query->rep->best();
        if (!best)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT,
                              "query: no best path built yet (this call asked kpmp's worker for one, built at its "
                              "next pause: ask again after the next advance)");
        *out = newSolution(std::move(best), query->scene);
    });
}

kpmp_status kpmp_query_finish(kpmp_query *query, kpmp_solution **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(query, "query");
        *out = newSolution(query->rep->finishShared(), query->scene);
    });
}

kpmp_status kpmp_query_finish_within(kpmp_query *query, double milliseconds, kpmp_query_status *status,
                                     kpmp_solution **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(query, "query");
        require(status, "status");
        if (std::isnan(milliseconds) || milliseconds < 0.0)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "milliseconds: must be 0 (do not advance) or positive");
        std::shared_ptr<const kpmp::Solution> result = query->rep->finishWithin(milliseconds);
        if (!result)
        {
            *status = KPMP_QUERY_RUNNING;
            return;
        }
        const kpmp_query_status over = result->solved ? KPMP_QUERY_SOLVED : KPMP_QUERY_FAILED;
        *out = newSolution(std::move(result), query->scene);  // first: it may fail, and status says over
        *status = over;
    });
}

void kpmp_query_destroy(kpmp_query *query)
{
    if (!query)
        return;
    // O(1) for the caller: the search is told to stop, and it unwinds and frees its tree on
    // kpmp's release thread; what is left here (the handle, a reference to the scene) is small.
    kpmp::retire(query->rep);
    delete query;
}

kpmp_status kpmp_query_cancel(kpmp_query *query)
{
    return guard([&] {
        require(query, "query");
        query->rep->cancel();
    });
}

kpmp_status kpmp_query_progress(const kpmp_query *query, kpmp_query_info *out)
{
    return guard([&] {
        require(query, "query");
        writeResult(out, "kpmp_query_info", [&](kpmp_query_info &p) {
            p.propagations = query->rep->work();
            p.last_advance_propagations = query->rep->lastAdvanceWork();
            p.end = query->rep->end();
        });
    });
}

kpmp_status kpmp_solution_check_from(const kpmp_solution *solution, size_t step_index, const kpmp_state *measured,
                                     double tolerance, kpmp_execution_check *out)
{
    return guard([&] {
        require(solution, "solution");
        require(measured, "measured");
        if (!solution->scene)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "solution: it holds no path of a scene");
        if (std::isnan(tolerance))
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "tolerance: not a number");
        const kpmp::LoadedScene &scene = *solution->scene;
        const kpmp::WorldState w = kpmp::worldStateIn(scene, measured->rep);
        const kpmp::ExecutionCheck c =
            kpmp::checkFrom(scene, solution->rep, step_index, w, tolerance > 0.0 ? tolerance : 0.01);
        writeResult(out, "kpmp_execution_check", [&](kpmp_execution_check &o) {
            o.reaches_goal = c.reachesGoal;
            o.valid = c.valid;
            o.first_invalid = c.firstInvalid;
            o.departs_at = c.departsAt;
            o.start_deviation = c.startDeviation;
            o.max_deviation = c.maxDeviation;
            o.goal_distance = c.goalDistance;
            o.steps = c.steps;
        });
    });
}

void kpmp_executor_def_init(kpmp_executor_def *def)
{
    if (!def)
        return;
    const kpmp::ClosedLoopSettings d;
    *def = {};
    def->struct_size = sizeof *def;
    def->budget_ms = d.budgetMs;
    def->budget_propagations = d.budgetPropagations;
    def->check_every = d.checkEvery;
    def->max_replans = d.maxReplans;
    def->tolerance = d.tolerance;
    def->aim = d.aim;
    def->rest_speed = d.restSpeed;
    def->max_rest_steps = d.maxRestSteps;
    def->open_loop = d.closed ? 0 : 1;
    def->track_frequency = d.trackFrequency;
}

kpmp_status kpmp_executor_create(kpmp_executor **out, const kpmp_planner *planner, const kpmp_state *start,
                                 const kpmp_goal *goal, const kpmp_executor_def *def)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(planner, "planner");
        require(def, "def");
        requireLayout<kpmp_executor_def>(def->struct_size, "kpmp_executor_def");
        quietOmpl();
        const auto &base = planner->session->scene();
        const std::shared_ptr<const kpmp::LoadedScene> &root = base->root ? base->root : base;
        const kpmp::LiveState from = start ? start->rep : kpmp::startState(base);
        std::optional<kpmp::Goal> g;
        if (goal)
            g = readGoal(goal, *base);
        else if (base->root)
            g = base->scene.goal;  // a derived scene's own goal
        kpmp::ClosedLoopSettings loop;
        loop.budgetMs = def->budget_ms;
        loop.budgetPropagations = def->budget_propagations;
        loop.checkEvery = def->check_every;
        loop.maxReplans = def->max_replans;
        loop.tolerance = def->tolerance;
        loop.aim = def->aim;
        loop.restSpeed = def->rest_speed;
        loop.maxRestSteps = def->max_rest_steps;
        loop.closed = def->open_loop == 0;
        loop.trackFrequency = def->track_frequency;
        auto executor = std::make_unique<kpmp_executor>();
        executor->rep = std::make_unique<kpmp::ClosedLoop>(root, planner->session->settings(), from, g, loop);
        *out = executor.release();
    });
}

// The kernel's phases are the ABI's, value for value (the command casts one to the other).
static_assert(static_cast<int>(kpmp::ClosedLoop::Phase::Planning) == KPMP_EXECUTOR_PLANNING &&
                  static_cast<int>(kpmp::ClosedLoop::Phase::Executing) == KPMP_EXECUTOR_EXECUTING &&
                  static_cast<int>(kpmp::ClosedLoop::Phase::Waiting) == KPMP_EXECUTOR_WAITING &&
                  static_cast<int>(kpmp::ClosedLoop::Phase::Reached) == KPMP_EXECUTOR_REACHED &&
                  static_cast<int>(kpmp::ClosedLoop::Phase::Failed) == KPMP_EXECUTOR_FAILED &&
                  static_cast<int>(kpmp::ClosedLoop::Phase::BackingOff) == KPMP_EXECUTOR_BACKING_OFF,
              "kpmp::ClosedLoop::Phase and kpmp_executor_phase differ");

kpmp_status kpmp_executor_step(kpmp_executor *executor, const kpmp_state *measured, kpmp_command *out)
{
    return guard([&] {
        require(executor, "executor");
        require(measured, "measured");
        const kpmp::ClosedLoop::Command c = executor->rep->step(measured->rep);
        writeResult(out, "kpmp_command", [&](kpmp_command &o) {
            o.phase = static_cast<kpmp_executor_phase>(c.phase);
            o.force_x = c.actuation.force.x;
            o.force_y = c.actuation.force.y;
            o.torque_count = std::min<std::size_t>(c.actuation.torques.size(), 8);
            for (std::size_t k = 0; k < o.torque_count; ++k)
                o.torques[k] = c.actuation.torques[k];
            o.plan_step = c.planStep;
            o.replans = executor->rep->replans();
            o.plain_fallbacks = executor->rep->plainFallbacks();
            o.back_offs = executor->rep->backOffs();
        });
    });
}

kpmp_status kpmp_executor_plan(const kpmp_executor *executor, kpmp_solution **out)
{
    return guard([&] {
        require(out, "out");
        *out = nullptr;
        require(executor, "executor");
        const std::shared_ptr<const kpmp::Solution> &plan = executor->rep->plan();
        if (!plan)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, "executor: no plan made yet (step it until it executes)");
        *out = newSolution(plan, executor->rep->planScene());
    });
}

const char *kpmp_executor_problem(const kpmp_executor *executor)
{
    return executor ? executor->rep->lastProblem().c_str() : "";
}

void kpmp_executor_destroy(kpmp_executor *executor)
{
    delete executor;  // the loop retires its query on the release thread
}

}  // extern "C"
