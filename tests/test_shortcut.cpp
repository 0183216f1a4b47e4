// Shortcutting ends a push once the object is out of the way: a kappa path
// that pushes the blue cube through its gap and on to the goal at half effort,
// the cube ahead of the robot all the way, is cut to one that leaves the cube
// soon after the gap and drives round it. The shortened path is exact:
// replayed in fresh worlds, every state is valid and the last one is in the
// goal. Without the release edit the cube still ends beside the goal. Plain
// mode is not asserted: on this fixture its shortened path still pushes the
// cube all the way (measured).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "loading/loaded_scene.hpp"
#include "paths/path_simulator.hpp"
#include "session/planner_session.hpp"
#include "paths/replay.hpp"
#include "shortcut/shortcut.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    constexpr std::size_t kBlueCube = 0;

    /// Builds a path of one-step controls by driving the robot: each control
    /// heads the tool along `heading(state)` at `effort`, until `done(state)`.
    /// Every state on the way must be valid (the fixture is an exact path).
    template <class Heading, class Done>
    void drive(const Problem &p, const PhysicsValidityChecker &checker, WorldState &w, double effort,
               Heading heading, Done done, std::vector<Segment> &path)
    {
        for (int k = 0; k < 400 && !done(w); ++k)
        {
            std::vector<double> u(p.controlDimension(), 0.0);
            if (p.controlDimension() > p.robot().controlDimension())
                u.back() = 1.0;  // kappa's selector: the control as given
            p.robot().setEffort(effort, u.data());
            p.robot().aim(w, heading(w), u.data());
            WorldState next;
            const StepOutcome out = step(p, w, u.data(), p.scene().physics.stepsPerPropagation, next, {true});
            assert_false(out.forbiddenOnTheWay);
            const std::string why = checker.whyInvalid(next);
            if (!why.empty())
                fail_msg("the fixture path is invalid at step %d: %s", k, why.c_str());
            path.push_back({u, 1});
            w = next;
        }
        assert_true(done(w));
    }

    double towards(const WorldState &w, Vec2 target)
    {
        return std::atan2(target.y - w.robot().pose.y, target.x - w.robot().pose.x);
    }

    void shortcuttingEndsAPushEarly(kpmp_mode mode)
    {
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        const Goal &goal = ls->scene.goal;
        Problem p(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1);
        const auto &checker = static_cast<const PhysicsValidityChecker &>(*p.si()->getStateValidityChecker());
        WorldState w;
        p.startState(w);
        p.space().settle(w);
        std::vector<Segment> path;
        // Behind the blue cube, then straight through its gap pushing it, then on to the goal with the cube ahead.
        const Vec2 behind{4.4, 2.0};
        drive(p, checker, w, 0.5, [&](const WorldState &s) { return towards(s, behind); },
              [&](const WorldState &s) {
                  return std::hypot(s.robot().pose.x - behind.x, s.robot().pose.y - behind.y) < 0.05;
              },
              path);
        drive(p, checker, w, 0.5, [](const WorldState &) { return 0.0; },
              [](const WorldState &s) { return s.robot().pose.x > 5.6; }, path);
        drive(p, checker, w, 0.5, [&](const WorldState &) { return towards(w, goal.position); },
              [&](const WorldState &s) { return goalDistance(goal, s) <= goal.tolerance; }, path);
        const double pushedTo = w.object(kBlueCube).pose.x;  // the cube ends beside the goal
        const Replay before = replayPath(*ls, mode, path);

        const ShortcutResult cut = shortcutPath(*ls, mode, path, 100 * path.size(), 10);
        assert_true(cut.accepted > 0);
        // Merged segments keep to the planner's longest control: with at most 1 step, none is longer.
        const ShortcutResult capped = shortcutPath(*ls, mode, path, 100 * path.size(), 1);
        for (const Segment &s : capped.segments)
            assert_true(s.steps <= 1);
        const Replay after = replayPath(*ls, mode, cut.segments);
        for (const WorldState &s : after.states)
            assert_string_equal(checker.whyInvalid(s).c_str(), "");
        assert_true(goalDistance(goal, after.states.back()) <= goal.tolerance);
        // Shorter, and the push ended early: the cube stays at least a metre short of where the fixture left it.
        assert_true(after.steps.size() < before.steps.size());
        const double leftAt = after.states.back().object(kBlueCube).pose.x;
        if (!(leftAt < pushedTo - 1.0))
            fail_msg("the cube was pushed to x = %.2f (the fixture: %.2f)", leftAt, pushedTo);
        assert_true(leftAt > 5.0 + 0.25);  // but through the gap
    }

    void test_shortcutting_ends_a_push_early_in_kappa_mode(void **)
    {
        shortcuttingEndsAPushEarly(KPMP_MODE_KAPPA);
    }

    /// The edit rules, on hand-made costs (time s, P W) of a path planned at 10 s and 100 W.
    /// OMPL checks the goal where a motion ends; a solved path still ends at the step that first
    /// reaches it, where a replay, `kpmp robustness` or an executor stops. Long free-space holds
    /// make motions that pass through the goal more likely, so the car holds 12.
    void test_a_solved_path_ends_where_it_first_reaches_the_goal(void **)
    {
        std::ifstream in(KPMP_SOURCE_DIR "/scenes/car-push.json");
        std::stringstream text;
        text << in.rdbuf();
        std::string json = text.str();
        const std::string was = "\"reasoning\": { \"alpha\": 0.5 }";
        json.replace(json.find(was), was.size(), "\"reasoning\": { \"alpha\": 0.5, \"free_space_hold\": 12 }");
        const auto ls = loadScene(json, KPMP_SOURCE_DIR "/scenes");
        for (unsigned seed = 1; seed <= 4; ++seed)
        {
            PlannerSettings st;
            st.planner = "kpiece";
            st.seed = seed;
            st.timeLimit = 600.0;
            st.maxPropagations = 60000;  // a work budget: the same result on any machine
            st.shortcutBudget = -1;      // the path as the search returned it
            const Solution sol = PlannerSession(ls, st).solve();
            assert_true(sol.solved && sol.replayOk);
            assert_true(goalReached(ls->scene.goal, sol.states.back()));
            for (std::size_t k = 0; k + 1 < sol.states.size(); ++k)
                assert_false(goalReached(ls->scene.goal, sol.states[k]));
        }
    }

    std::string fileText(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /// A run that would leave the robot faster than its limit is held below it: the disc, its
    /// ontology's speed limit lowered to 0.6 m/s (its push alone would carry it past that), runs
    /// at full effort 2 m across free space, every state valid and below the limit, the last at
    /// the point. Without the retry the run breaks the limit and fails.
    void test_a_run_keeps_below_the_speed_limit(void **)
    {
        std::string ttl = fileText(KPMP_SOURCE_DIR "/scenes/holonomic-push.ttl");
        const std::string was = "kp:hasMaxSpeed \"4.0\"";
        assert_true(ttl.find(was) != std::string::npos);
        ttl.replace(ttl.find(was), was.size(), "kp:hasMaxSpeed \"0.6\"");
        char dir[] = "/tmp/kpmp-speed-XXXXXX";
        assert_non_null(mkdtemp(dir));
        const std::string copy = std::string(dir) + "/holonomic-push.ttl", imports = std::string(dir) + "/ontology";
        std::shared_ptr<const LoadedScene> ls;
        std::string error;
        {
            std::ofstream(copy) << ttl;
            if (symlink(KPMP_SOURCE_DIR "/scenes/ontology", imports.c_str()) != 0)  // what it imports
                error = "cannot link the ontology it imports";
            else
                try
                {
                    ls = loadScene(fileText(KPMP_SOURCE_DIR "/scenes/holonomic-push.json"), dir);
                }
                catch (const std::exception &e)
                {
                    error = e.what();
                }
            std::remove(copy.c_str());  // gone before any assertion can leave it
            std::remove(imports.c_str());
            rmdir(dir);
        }
        if (!ls)
            fail_msg("the scene copy did not load: %s", error.c_str());
        assert_true(ls->scene.robot.maxSpeed == 0.6);
        shortcutting::PathSimulator sim(*ls, KPMP_MODE_KAPPA);
        WorldState from;
        sim.start(from);
        shortcutting::Target to;
        to.kind = shortcutting::Target::Kind::Point;
        to.point = {3.5, 3.0};
        shortcutting::Run run;
        std::size_t steps = 0;
        assert_true(sim.runTowards(from, {}, to, 1.0, {1e9, 1e9}, run, steps));
        double fastest = std::hypot(run.end.robot().vx, run.end.robot().vy);
        for (const WorldState &s : run.starts)
            fastest = std::max(fastest, std::hypot(s.robot().vx, s.robot().vy));
        if (!(fastest <= 0.6 && fastest > 0.3))  // near the limit, not crawling
            fail_msg("the run's fastest speed is %.3f m/s", fastest);
        assert_true(std::hypot(run.end.robot().pose.x - 3.5, run.end.robot().pose.y - 3.0) <=
                    shortcutting::kRunTolerance + 1e-9);
    }

    /// A quick search's path is still edited along its length: the default budget is at least
    /// twice what re-simulating the rest of the path from each of its controls costs, not only
    /// the search's propagations (holonomic-push, seed 2: a few hundred).
    void test_a_quick_search_still_gets_its_path_shortened(void **)
    {
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
        PlannerSettings st;
        st.planner = "kpiece";
        st.seed = 2;
        st.timeLimit = 600.0;
        st.maxPropagations = 60000;
        const Solution sol = PlannerSession(ls, st).solve();
        assert_true(sol.solved && sol.replayOk);
        st.shortcutBudget = -1;
        const Solution found = PlannerSession(ls, st).solve();
        std::size_t rest = 0, pass = 0;
        for (std::size_t i = found.segments.size(); i-- > 0;)
        {
            rest += found.segments[i].steps;
            pass += rest;
        }
        assert_true(2 * pass > found.propagations);  // the fixture: the search alone would give less
        if (!(sol.shortcutSteps > found.propagations))
            fail_msg("%zu steps re-simulated, the search propagated %zu", sol.shortcutSteps, found.propagations);
        assert_true(sol.figures.duration < sol.before.duration);
        assert_true(sol.before.duration == found.figures.duration);
    }

    void test_each_cost_has_its_edit_rule(void **)
    {
        using shortcutting::Cost;
        using shortcutting::Objective;
        const Cost planned{10.0, 100.0};
        const Objective duration{KPMP_SHORTCUT_DURATION, planned}, power{KPMP_SHORTCUT_POWER, planned},
            balanced{KPMP_SHORTCUT_BALANCED, planned};
        const Cost fast{5.0, 95.0}, gentle{8.0, 60.0}, slowCheap{12.0, 40.0}, same{10.0, 100.0};
        // Duration: shorter, P not higher. Power: lower P, not longer.
        assert_true(duration.better(fast, planned) && duration.better(gentle, planned));
        assert_false(duration.better(slowCheap, planned) || duration.better(same, planned));
        assert_false(duration.better(fast, gentle));  // shorter, but P may not rise
        assert_true(power.better(gentle, planned));
        assert_false(power.better(gentle, fast));  // less P, but the duration may not rise
        assert_false(power.better(slowCheap, planned) || power.better(same, planned));
        // Neither of those trades one figure for the other; balanced does: the larger share falls. fast: max(0.5, 0.95) = 0.95; gentle: max(0.8, 0.6) = 0.8.
        assert_true(balanced.better(gentle, fast) && !balanced.better(fast, gentle));
        assert_true(balanced.better(fast, planned) && !balanced.better(same, planned));
        assert_false(balanced.better(slowCheap, planned));  // 1.2 of the planned duration
        // A tie on the larger share: the sum of the shares decides.
        assert_true(balanced.better(Cost{8.0, 50.0}, Cost{8.0, 70.0}));
        assert_false(balanced.better(Cost{8.0, 70.0}, Cost{8.0, 50.0}));
    }

}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_shortcutting_ends_a_push_early_in_kappa_mode),
        cmocka_unit_test(test_each_cost_has_its_edit_rule),
        cmocka_unit_test(test_a_run_keeps_below_the_speed_limit),
        cmocka_unit_test(test_a_quick_search_still_gets_its_path_shortened),
        cmocka_unit_test(test_a_solved_path_ends_where_it_first_reaches_the_goal),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
