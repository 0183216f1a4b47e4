#include "execution/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "checks/execution_check.hpp"
#include "core/error.hpp"
#include "physics/goal_pose.hpp"

namespace kpmp
{
    namespace
    {
        /// The fastest body of the measured world (every robot body, as its joints and their rates
        /// move it, and the objects in it), m/s.
        double fastest(const LoadedScene &root, const LiveState &m)
        {
            double v = 0.0;
            const WorldState robot = robotStateIn(root, m);
            for (std::size_t b = 0; b < robot.robotBodies; ++b)
                v = std::max(v, std::hypot(robot.bodies[b].vx, robot.bodies[b].vy));
            for (const LiveObject &o : m.objects)
                if (o.present)
                    v = std::max(v, std::hypot(o.velocity.vx, o.velocity.vy));
            return v;
        }

    }  // namespace

    ClosedLoop::ClosedLoop(std::shared_ptr<const LoadedScene> root, PlannerSettings settings, const LiveState &start,
                           std::optional<Goal> goal, ClosedLoopSettings loop)
      : root_(std::move(root)), settings_(std::move(settings)), goal_(goal ? *goal : root_->scene.goal), loop_(loop)
    {
        if (settings_.mode == KPMP_MODE_KAPPA_FIRST)  // its plans are queries in slices: one search each
            throw Error(KPMP_E_INVALID_ARGUMENT, "mode: kappa-first races two searches, and a closed loop plans in "
                                                 "slices, one search (kappa, with plain for a start kappa refuses)");
        const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
        if (bad(loop_.budgetMs) || loop_.budgetMs > 1e6)
            throw Error(KPMP_E_INVALID_ARGUMENT, "budget_ms: a number from 0 to 1000000");
        if (loop_.budgetMs == 0.0 && loop_.budgetPropagations == 0)
            throw Error(KPMP_E_INVALID_ARGUMENT, "budget_ms, budget_propagations: both 0; give a planning budget per step");
        if (loop_.checkEvery == 0)
            throw Error(KPMP_E_INVALID_ARGUMENT, "check_every: at least 1 plan step");
        if (bad(loop_.tolerance) || loop_.tolerance == 0.0 || loop_.tolerance > 100.0)
            throw Error(KPMP_E_INVALID_ARGUMENT, "tolerance: a distance above 0 and up to 100 m");
        // A correction held for a Box2D step overshoots once the frequency nears the step rate.
        const double fastest = 0.5 / root_->scene.physics.timeStep;
        if (bad(loop_.trackFrequency) || loop_.trackFrequency > fastest)
            throw Error(KPMP_E_INVALID_ARGUMENT, "track_frequency: a frequency from 0 (no feedback) to " +
                                                     std::to_string(fastest) +
                                                     " rad/s (half the scene's Box2D steps a second)");
        if (!(loop_.aim > 0.0 && loop_.aim <= 1.0))
            throw Error(KPMP_E_INVALID_ARGUMENT, "aim: a share above 0 and up to 1 of the goal's tolerance");
        if (bad(loop_.restSpeed) || loop_.restSpeed > 100.0)
            throw Error(KPMP_E_INVALID_ARGUMENT, "rest_speed: a speed from 0 to 100 m/s");
        if (settings_.threads > 1)
            throw Error(KPMP_E_INVALID_ARGUMENT, "threads: a closed loop plans with one search (threads 0 or 1)");
        requireStateOf(*root_, start, "start", "the planner's");
        beginQuery(start);
    }

    ClosedLoop::~ClosedLoop()
    {
        retire(query_);
    }

    void ClosedLoop::beginQuery(const LiveState &measured)
    {
        Goal aimed = goal_;
        if (aimed.forTool)
            aimed.tolerance *= loop_.aim;
        std::shared_ptr<const LoadedScene> scene;
        try
        {
            scene = deriveScene(measured, aimed);
        }
        catch (const Error &e)
        {
            lastProblem_ = e.what();
            // A robot no scene can start from because of where it stands (a link past the workspace, a
            // body pressed into a fixed one: what a push can mend) is backed off in the scene last
            // planned in (else the file's): it holds the same objects.
            const std::shared_ptr<const LoadedScene> &last = planScene_ ? planScene_ : root_;
            const bool pushable = lastProblem_.find("outside the workspace") != std::string::npos ||
                                  lastProblem_.find("overlaps fixed object") != std::string::npos;
            if (e.status() == KPMP_E_SCENE && lastProblem_.rfind("robot.", 0) == 0 && pushable)
            {
                try
                {
                    backOff(last, worldStateIn(*last, measured));
                    return;
                }
                catch (const Error &)  // the world no longer fits that scene, or no search could be made
                {
                }
            }
            planAgain();
            return;
        }
        try
        {
            PlannerSettings s = settings_;
            const std::string broken = startRuleBroken(*scene, s.mode);
            if (!broken.empty())
            {
                // The documented fallback: a start that breaks κ's touch rules alone is planned in plain mode.
                if (s.mode != KPMP_MODE_KAPPA || !startRuleBroken(*scene, KPMP_MODE_PLAIN).empty())
                {
                    lastProblem_ = "robot.start: " + broken;
                    backOff(scene, startWorldState(scene->scene, scene->geometry->robot()));
                    return;
                }
                s.mode = KPMP_MODE_PLAIN;
                ++plainFallbacks_;
            }
            query_ = std::make_unique<SlicedQuery>(scene, s);
            queryScene_ = std::move(scene);
            phase_ = Phase::Planning;
        }
        catch (const Error &e)
        {
            lastProblem_ = e.what();
            planAgain();
        }
    }

    bool ClosedLoop::countReplan()
    {
        retire(query_);
        if (!loop_.closed || replans_ >= loop_.maxReplans)
        {
            phase_ = Phase::Failed;
            return false;
        }
        ++replans_;
        return true;
    }

    void ClosedLoop::planAgain()
    {
        if (countReplan())
            waitForRest();
    }

    void ClosedLoop::waitForRest()
    {
        phase_ = Phase::Waiting;
        restSteps_ = 0;
    }

    void ClosedLoop::backOff(std::shared_ptr<const LoadedScene> scene, WorldState start)
    {
        // Made first: if it cannot be, nothing has changed (no replan counted, no phase without a search).
        auto search = std::make_unique<BackOff>(std::move(scene), std::move(start), loop_.tolerance,
                                                loop_.maxRestSteps, loop_.restSpeed);
        if (!countReplan())
            return;
        backOff_ = std::move(search);
        backOffLeft_ = 0;
        phase_ = Phase::BackingOff;
    }

    ClosedLoop::Command ClosedLoop::backingOff(const LiveState &measured)
    {
        if (!backOff_->done())
        {
            // Within the call's time budget (at least one candidate), or one candidate a call under a
            // work budget: the way chosen is the same either way.
            const auto begun = std::chrono::steady_clock::now();
            const auto spent = [&] {
                return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begun).count();
            };
            while (backOff_->tryNext() && loop_.budgetMs > 0.0 && spent() < loop_.budgetMs)
            {
            }
            if (!backOff_->done())
                return idle();
            if (!backOff_->best() || !backOff_->stillAt(measured, loop_.tolerance))
            {
                // No push gets out, or the world moved while one was sought: wait for the world to
                // settle, as before a plan, and try again.
                lastProblem_ += backOff_->best() ? std::string(" (the world moved while a way out was sought)")
                                                 : " (no way out found in " + std::to_string(backOff_->candidates()) +
                                                       " pushes)";
                backOff_.reset();
                waitForRest();
                return idle();
            }
            ++backOffs_;
            backOffLeft_ = backOff_->best()->steps;
        }
        Command c = idle();
        c.actuation = backOff_->best()->actuation;
        if (--backOffLeft_ == 0)
        {
            backOff_.reset();
            waitForRest();  // then planned from again, at rest
        }
        return c;
    }

    bool ClosedLoop::planHolds(const LiveState &measured, std::size_t stepIndex)
    {
        try
        {
            const WorldState world = worldStateIn(*planScene_, measured);
            // Within the tolerance of where the plan has the tool and every object, the plan holds: a
            // push is chaotic (an arm's plan that reaches the goal from its own start misses it from
            // a start 1e-4 rad off), so a world a little off is followed, and checked again next step.
            if (placeDeviation(plan_->states[stepIndex], world) <= loop_.tolerance)
                return true;
            // Farther off: does the rest of the plan, re-simulated from the world as it is, still arrive?
            return checkFrom(*planScene_, *plan_, stepIndex, world, loop_.tolerance).reachesGoal;
        }
        catch (const Error &e)  // the world no longer fits the plan (an object taken out or put in)
        {
            lastProblem_ = e.what();
            return false;
        }
    }

    bool ClosedLoop::goalMet(const LiveState &measured) const
    {
        const std::shared_ptr<const LoadedScene> &scene = planScene_ ? planScene_ : queryScene_;
        if (!scene)
            return false;
        Goal judged = scene->scene.goal;  // its objects resolved in that scene; the whole tolerance
        judged.tolerance = goal_.tolerance;
        try
        {
            return goalReached(judged, worldStateIn(*scene, measured));
        }
        catch (const Error &)
        {
            return false;
        }
    }

    ClosedLoop::Command ClosedLoop::idle() const
    {
        Command c;
        c.phase = phase_;
        c.planStep = step_;
        return c;
    }

    ClosedLoop::Command ClosedLoop::step(const LiveState &measured)
    {
        requireStateOf(*root_, measured, "measured", "the executor's");
        if (phase_ == Phase::Reached || phase_ == Phase::Failed)
            return idle();
        if (goalMet(measured))
        {
            retire(query_);
            phase_ = Phase::Reached;
            return idle();
        }
        switch (phase_)
        {
            case Phase::Waiting:
                if (fastest(*root_, measured) < loop_.restSpeed || ++restSteps_ >= loop_.maxRestSteps)
                    beginQuery(measured);
                return idle();
            case Phase::Planning:
            {
                kpmp_query_status status;
                try
                {
                    status = query_->advance(loop_.budgetPropagations, loop_.budgetMs);
                }
                catch (const Error &e)
                {
                    lastProblem_ = e.what();
                    planAgain();
                    return idle();
                }
                if (status == KPMP_QUERY_RUNNING)
                    return idle();
                plan_ = query_->finishShared();
                planScene_ = queryScene_;
                retire(query_);
                step_ = sub_ = 0;
                checkDue_ = false;
                phase_ = Phase::Executing;
                // Planned from the world as it was when the query began: does it still hold?
                if (loop_.closed && !planHolds(measured, 0))
                {
                    planAgain();
                    return idle();
                }
                return execute(measured);  // its first step, now
            }
            case Phase::Executing:
                return execute(measured);
            case Phase::BackingOff:
                return backingOff(measured);
            default:
                return idle();
        }
    }

    ClosedLoop::Command ClosedLoop::execute(const LiveState &measured)
    {
        if (checkDue_)
        {
            checkDue_ = false;
            if (loop_.closed && step_ % loop_.checkEvery == 0 && !planHolds(measured, step_))
            {
                planAgain();
                return idle();
            }
        }
        if (step_ >= plan_->steps.size())  // over short of the goal (else goalMet ended it)
        {
            planAgain();
            return idle();
        }
        const StepRecord &r = plan_->steps[step_];
        Command c;
        c.phase = Phase::Executing;
        c.actuation = r.actuation;
        c.planStep = step_;
        const long boxSteps =
            std::max(1L, std::lround(r.duration / planScene_->scene.physics.timeStep));
        const RobotModel &robot = planScene_->geometry->robot();
        if (loop_.closed && loop_.trackFrequency > 0.0 && robot.tracks())
            robot.track(plan_->states[step_], plan_->states[step_ + 1], r.duration,
                        static_cast<double>(sub_) / static_cast<double>(boxSteps), measured.joints,
                        measured.jointRates, loop_.trackFrequency, c.actuation);
        if (static_cast<long>(++sub_) >= boxSteps)
        {
            ++step_;
            sub_ = 0;
            checkDue_ = true;
        }
        return c;
    }
}  // namespace kpmp
