// Drawing worlds from a scene's uncertainty: spreads read from a scene file
// (an object's own over the scene-wide default), draws that follow their
// distribution, a body's draws independent of every other body's spreads, and
// a drawn start that overlaps a wall settled out of it; robust planning's worlds: a broken one
// counts against the share, a free step taken unsimulated, target controls heading a straggler.
#include <cmath>
#include <string>
#include <vector>

#include "robustness/drawn_world.hpp"
#include "loading/loaded_scene.hpp"
#include "robustness/plan_judge.hpp"
#include "core/error.hpp"
#include "planning/problem.hpp"
#include "planning/robust_worlds.hpp"
#include "planning/step.hpp"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    std::string scene(const std::string &firstUncertainty, const std::string &block, double firstX = 2.0)
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": "spreads",
          "workspace": {"min": [0, 0], "max": [6, 4]},
          "robot": {"type": "disc", "radius": 0.2, "mass": 1.0, "ground_friction": 0.1,
                    "force_range": [0, 5], "max_force": 20, "max_speed": 3, "start": [1, 2]},
          "fixed": [{"name": "wall", "shape": {"type": "box", "width": 0.2, "depth": 4}, "pose": [5.9, 2]}],
          "movable": [{"name": "a", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [)" + std::to_string(firstX) + R"(, 1, 0], "mass": 2.0, "ground_friction": 0.5, "class": "free")" +
               (firstUncertainty.empty() ? "" : ", \"uncertainty\": " + firstUncertainty) + R"(},
                      {"name": "b", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
                       "pose": [3, 3, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"}],
          "goal": {"position": [4, 2], "tolerance": 0.2})" +
               (block.empty() ? "" : ", \"uncertainty\": " + block) + "}";
    }

    double mean(const std::vector<double> &v)
    {
        double s = 0.0;
        for (double x : v)
            s += x;
        return s / static_cast<double>(v.size());
    }
    double deviation(const std::vector<double> &v)
    {
        const double m = mean(v);
        double s = 0.0;
        for (double x : v)
            s += (x - m) * (x - m);
        return std::sqrt(s / static_cast<double>(v.size() - 1));
    }

    void test_an_objects_own_spread_wins_over_the_default(void **)
    {
        const auto ls = loadScene(scene(R"({"mass": {"gaussian": 0.1}})",
                                        R"({"objects": {"mass": {"uniform": [0.5, 2], "relative": true},
                                             "position": {"gaussian": 0.01}}})"),
                                  ".");
        const MovableObject &a = ls->scene.movable[0], &b = ls->scene.movable[1];
        assert_true(a.uncertainty.mass.kind == Spread::Kind::Gaussian && a.uncertainty.mass.low == 0.1);
        assert_true(b.uncertainty.mass.kind == Spread::Kind::Uniform && b.uncertainty.mass.relative);
        assert_true(a.uncertainty.position.kind == Spread::Kind::Gaussian);  // the default fills what a leaves out
        assert_false(ls->scene.robot.uncertainty.any());
        assert_true(ls->scene.uncertain());
        assert_false(loadScene(scene("", ""), ".")->scene.uncertain());
    }

    void test_draws_follow_their_distribution(void **)
    {
        const auto ls = loadScene(scene(R"({"mass": {"gaussian": 0.1, "relative": true}, "heading": {"uniform": [-0.2, 0.1]}})",
                                        R"({"objects": {"ground_friction": {"uniform": [0.8, 1.2], "relative": true}}})"),
                                  ".");
        std::vector<double> mass, friction, heading;
        for (std::uint64_t k = 0; k < 4000; ++k)
        {
            Scene s = ls->scene;
            drawScene(s, 5, k);
            mass.push_back(s.movable[0].mass);
            friction.push_back(s.movable[1].groundFriction);
            heading.push_back(s.movable[0].pose.theta);
            assert_true(s.movable[1].groundFriction >= 0.4 && s.movable[1].groundFriction <= 0.6);
            assert_true(s.movable[0].pose.theta >= -0.2 && s.movable[0].pose.theta <= 0.1);
            assert_true(s.movable[1].mass == 1.0);  // b's mass has no spread
        }
        // Gaussian about 2 kg with sd 0.2 kg; uniform 0.4..0.6 (mean 0.5, sd 0.2 / sqrt 12 * 0.5... 0.0577);
        // uniform -0.2..0.1 rad (mean -0.05).
        assert_true(std::fabs(mean(mass) - 2.0) < 0.01);
        assert_true(std::fabs(deviation(mass) - 0.2) < 0.01);
        assert_true(std::fabs(mean(friction) - 0.5) < 0.004);
        assert_true(std::fabs(deviation(friction) - 0.2 / std::sqrt(12.0)) < 0.003);
        assert_true(std::fabs(mean(heading) + 0.05) < 0.005);
    }

    void test_a_bodys_draws_ignore_other_bodies_spreads(void **)
    {
        const auto one = loadScene(scene("", R"({"objects": {"mass": {"gaussian": 0.3}}})"), ".");
        const auto two = loadScene(scene(R"({"position": {"gaussian": 0.05}, "mass": {"gaussian": 0.3}})",
                                         R"({"objects": {"mass": {"gaussian": 0.3}}})"),
                                   ".");
        for (std::uint64_t k = 0; k < 50; ++k)
        {
            Scene s1 = one->scene, s2 = two->scene;
            drawScene(s1, 9, k);
            drawScene(s2, 9, k);
            assert_true(s1.movable[1].mass == s2.movable[1].mass);  // b drawn the same
            assert_true(s1.movable[0].mass == s2.movable[0].mass);  // a's mass comes first in its stream
            assert_true(s1.movable[0].mass != s1.movable[1].mass);
        }
        Scene s = one->scene, t = one->scene;
        drawScene(s, 9, 0);
        drawScene(t, 10, 0);
        assert_true(s.movable[0].mass != t.movable[0].mass);
    }

    void test_a_start_drawn_into_a_wall_is_settled_out(void **)
    {
        // Box a stands 2 cm from the wall's face; shifted 5 cm east it is drawn 3 cm into the wall.
        const double x = 5.8 - 0.2 - 0.02;
        const auto ls = loadScene(scene(R"({"position": {"uniform": [0.05, 0.05]}})", "", x), ".");
        const std::unique_ptr<DrawnWorld> w = drawWorld(ls->scene, 1, 0);
        assert_true(w->settled.object == 0 && w->settled.largestMove > 0.02);
        const double faceGap = 5.8 - (w->start.object(0).pose.x + 0.2);
        // Out of the wall (Box2D's push carries it a little beyond its skin), not back where it was.
        assert_true(faceGap > -0.011 && faceGap < 0.02);
        // And at rest: a second more of physics moves nothing.
        assert_true(restlessness(w->scene, *w->geometry, 1.0) < kSettledMove);
    }
    void test_a_broken_world_counts_against_the_share(void **)
    {
        const auto ls = loadScene(scene("", ""), ".");
        // Two drawn worlds: the scene's own, and one whose robot starts inside the wall.
        Scene inWall = ls->scene;
        inWall.robot.start = {5.9, 2.0, 0.0};
        const SceneGeometry wallGeometry(inWall);
        const std::vector<ParticleWorld> worlds{
            {&ls->scene, ls->geometry.get(), startWorldState(ls->scene, ls->geometry->robot())},
            {&inWall, &wallGeometry, startWorldState(inWall, wallGeometry.robot())}};
        for (const double share : {1.0, 0.6})
        {
            Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
            problem.setRobust(std::make_unique<RobustWorlds>(worlds, share, false));
            const RobustWorlds &robust = *problem.robust();
            ompl::base::ScopedState<> start(problem.si());
            WorldState w;
            problem.startState(w);
            problem.space().write(w, start.get());
            problem.space().read(start.get(), w);
            const std::shared_ptr<const Particles> p = robust.find(w);
            assert_non_null(p.get());
            assert_true(p->fates[0] == ParticleFate::Going && p->fates[1] == ParticleFate::Broken);
            assert_int_equal(robust.alive(*p), 2);  // the nominal world and the first drawn one
            // All 3 of 3 needed: the start is not valid; 2 of 3 (0.6 x 3 rounded up): it is.
            assert_int_equal(robust.needed(), share == 1.0 ? 3 : 2);
            assert_int_equal(problem.si()->isValid(start.get()), share < 1.0);
        }
    }

    /// Propagates `from` under a uniform (not directed) control of heading `heading` at full force.
    void pushOnce(Problem &problem, const WorldState &from, double heading, WorldState &end)
    {
        const auto &si = problem.si();
        ompl::base::State *a = si->allocState(), *b = si->allocState();
        ompl::control::Control *c = si->allocControl();
        double *u = c->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        u[0] = heading;
        u[1] = 1.0;
        u[2] = 0.99;  // uniform
        problem.space().write(from, a);
        si->getStatePropagator()->propagate(a, c, si->getPropagationStepSize(), b);
        problem.space().read(b, end);
        si->freeControl(c);
        si->freeState(a);
        si->freeState(b);
    }

    /// One step north from the scene's start in three drawn worlds (±20 % mass and friction, 1 cm
    /// of pose noise): each world's end must be the one its own simulation gives. How many of
    /// the three took the nominal robot's end unsimulated.
    std::size_t followedInOneStep(const std::string &text, bool robotAsNominal)
    {
        const auto ls = loadScene(text, ".");
        std::vector<std::unique_ptr<DrawnWorld>> drawn;
        std::vector<ParticleWorld> worlds;
        for (std::uint64_t k = 0; k < 3; ++k)
        {
            drawn.push_back(drawWorld(ls->scene, 7, k, 3));
            worlds.push_back({&drawn.back()->scene, drawn.back()->geometry.get(), drawn.back()->start, robotAsNominal});
        }
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        problem.setRobust(std::make_unique<RobustWorlds>(worlds, 0.5, false));
        const RobustWorlds &robust = *problem.robust();
        WorldState start, end;
        problem.startState(start);
        const std::shared_ptr<const Particles> before = robust.find(start);
        assert_non_null(before.get());
        const std::vector<double> u{M_PI / 2.0, 1.0, 0.99};  // north, full force, uniform
        pushOnce(problem, start, u[0], end);
        const std::shared_ptr<const Particles> after = robust.find(end);
        assert_non_null(after.get());
        assert_int_equal(robust.followedSteps() + robust.simulatedSteps(), worlds.size());
        const StepDecision d = problem.decide(start, u.data());
        const int steps = static_cast<int>(std::lround(problem.si()->getPropagationStepSize() /
                                                       ls->scene.physics.timeStep)) * d.hold;
        for (std::size_t k = 0; k < worlds.size(); ++k)
        {
            WorldState own = before->states[k];
            playStep(problem, *worlds[k].scene, *worlds[k].geometry, own, d.actuation, steps, false);
            assert_int_equal(own.bodies.size(), after->states[k].bodies.size());
            assert_memory_equal(own.bodies.data(), after->states[k].bodies.data(), own.bodies.size() * sizeof(BodyState));
        }
        return robust.followedSteps();
    }

    void test_drawn_worlds_take_a_free_step_as_they_would_simulate_it(void **)
    {
        const std::string spreads = R"({"objects": {"mass": {"uniform": [0.8, 1.2], "relative": true},
            "ground_friction": {"uniform": [0.8, 1.2], "relative": true}, "position": {"gaussian": 0.01}}})";
        // From (1, 2), north: both boxes out of reach. Every world follows the nominal robot.
        assert_int_equal(followedInOneStep(scene("", spreads), true), 3);
        // A drawn robot, or one the nominal robot's end does not stand for: each world simulates.
        assert_int_equal(followedInOneStep(scene("", spreads), false), 0);
        // Just south of box b (at (3, 3)), pushing it north: each world simulates its own push.
        std::string beside = scene("", spreads);
        beside.replace(beside.find(R"("start": [1, 2])"), 15, R"("start": [3, 2.55])");
        assert_int_equal(followedInOneStep(beside, true), 0);
    }

    /// The headings of the target-band controls among `samples` sampled at `state`, as KPIECE1 samples.
    std::vector<double> targetBandHeadings(Problem &problem, const ompl::base::State *state, int samples)
    {
        const auto &si = problem.si();
        ompl::control::ControlSamplerPtr sampler = si->allocControlSampler();
        ompl::control::Control *c = si->allocControl(), *previous = si->allocControl();
        const ReasoningSettings &rs = problem.reasoner().knowledge().settings;
        std::vector<double> headings;
        for (int i = 0; i < samples; ++i)
        {
            sampler->sampleNext(c, previous, state);  // as KPIECE1 asks
            const double *u = c->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
            if (rs.selectorBand(u[2]) == ReasoningSettings::Selector::Target)
                headings.push_back(u[0]);
        }
        si->freeControl(c);
        si->freeControl(previous);
        return headings;
    }

    void test_once_a_world_arrives_target_controls_head_a_straggler_home(void **)
    {
        const auto ls = loadScene(scene("", ""), ".");
        // Two drawn worlds: one whose robot starts in the goal (4, 2): arrived; one whose robot
        // starts at (1, 3.5): on its way. The nominal robot starts at (1, 2).
        Scene atGoal = ls->scene, north = ls->scene;
        atGoal.robot.start = {4.0, 2.0, 0.0};
        north.robot.start = {1.0, 3.5, 0.0};
        const SceneGeometry atGoalGeometry(atGoal), northGeometry(north);
        const std::vector<ParticleWorld> worlds{
            {&atGoal, &atGoalGeometry, startWorldState(atGoal, atGoalGeometry.robot())},
            {&north, &northGeometry, startWorldState(north, northGeometry.robot())}};
        for (const bool robust : {true, false})
        {
            Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
            if (robust)
                problem.setRobust(std::make_unique<RobustWorlds>(worlds, 0.5, false));
            ompl::base::ScopedState<> start(problem.si());
            WorldState w;
            problem.startState(w);
            problem.space().settle(w);
            problem.space().write(w, start.get());
            const std::vector<double> headings = targetBandHeadings(problem, start.get(), 400);
            assert_true(headings.size() > 20);  // 15 % of the selector's range
            // With the worlds: each heads the straggler from (1, 3.5) straight for the goal.
            // Without: uniform, as every other control.
            std::size_t aimed = 0;
            for (const double h : headings)
                aimed += std::fabs(h - std::atan2(2.0 - 3.5, 4.0 - 1.0)) < 1e-9;
            assert_int_equal(aimed, robust ? headings.size() : 0);
        }
    }

    /// `plan` with each step from `from` on turned by `turn` radians.
    std::vector<PlayedStep> turnedFrom(std::vector<PlayedStep> plan, std::size_t from, double turn)
    {
        for (std::size_t k = from; k < plan.size(); ++k)
        {
            const Vec2 f = plan[k].actuation.force;
            plan[k].actuation.force = {std::cos(turn) * f.x - std::sin(turn) * f.y,
                                       std::sin(turn) * f.x + std::cos(turn) * f.y};
        }
        return plan;
    }

    void test_a_judged_edit_counts_what_a_play_from_the_start_counts(void **)
    {
        const std::string spreads = R"({"objects": {"mass": {"uniform": [0.8, 1.2], "relative": true},
            "ground_friction": {"uniform": [0.8, 1.2], "relative": true}, "position": {"gaussian": 0.01}}})";
        // The robot starts at (1, 2) beside box a at (1.4, 2): each world pushes its own box a
        // (another mass, friction and pose) east towards the goal at (4, 2).
        std::string text = scene("", spreads, 1.45);
        const std::string south = std::to_string(1.45) + ", 1, 0]";
        text.replace(text.find(south), south.size(), std::to_string(1.45) + ", 2, 0]");
        const std::string heavy = R"("mass": 2.0, "ground_friction": 0.5)";
        text.replace(text.find(heavy), heavy.size(), R"("mass": 0.5, "ground_friction": 0.3)");
        const auto ls = loadScene(text, ".");
        const Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 1, 1);
        std::vector<std::unique_ptr<DrawnWorld>> drawn;
        std::vector<ParticleWorld> worlds(1, ParticleWorld{&ls->scene, ls->geometry.get(), WorldState{}, true});
        problem.startState(worlds[0].start);
        for (std::uint64_t k = 0; k < 6; ++k)
        {
            drawn.push_back(drawWorld(ls->scene, 7, k, 6));
            worlds.push_back(particleWorld(*drawn.back()));
        }
        // East at 4 N, 0.1 s a step; then each edit turns the steps from some step on.
        std::vector<PlayedStep> plan(60);
        for (PlayedStep &p : plan)
            p = {Actuation{{4.0, 0.0}, 0.0, {}}, 6};
        // The judge plays on two threads (a problem each); each fresh count is one thread's.
        const Problem other(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 1, 1);
        PlanJudge judge(problem, worlds, plan, 3, &other);
        std::size_t most = 0, split = 0;
        for (const std::size_t from : {0u, 8u, 15u, 25u})
            for (const double turn : {0.0, 0.08, -0.15, 0.3, 1.2})
            {
                const std::vector<PlayedStep> edit = turnedFrom(plan, from, turn);
                const PlanJudge::Count fresh = PlanJudge(problem, worlds, edit, 3).successes();
                const PlanJudge::Count judged = judge.judge(edit, {});
                assert_int_equal(judged.first, fresh.first);
                assert_int_equal(judged.all, fresh.all);
                // Asked for more than it succeeds in, it stops short of that.
                assert_true(judge.judge(edit, {0, fresh.all + 1}).all <= fresh.all);
                assert_true(judge.judge(edit, {fresh.first + 1, 0}).first <= fresh.first);
                most = std::max(most, fresh.all);
                split += fresh.all > 0 && fresh.all < worlds.size();
            }
        // The edits tell the worlds apart: some succeed in every world, some in some of them.
        assert_int_equal(most, worlds.size());
        assert_true(split > 0);
        // An accepted edit is the plan the next edit is played from.
        const std::vector<PlayedStep> first = turnedFrom(plan, 20, 0.1), second = turnedFrom(first, 10, -0.1);
        judge.judge(first, {});
        judge.accept();
        assert_int_equal(judge.successes().all, PlanJudge(problem, worlds, first, 3).successes().all);
        assert_int_equal(judge.judge(second, {}).all, PlanJudge(problem, worlds, second, 3).successes().all);
        // One stopped short cannot be accepted.
        judge.judge(turnedFrom(plan, 0, 1.2), {0, worlds.size() + 1});
        kpmp_status refused = KPMP_OK;
        try
        {
            judge.accept();
        }
        catch (const Error &e)
        {
            refused = e.status();
        }
        assert_int_equal(refused, KPMP_E_INTERNAL);
    }

}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_an_objects_own_spread_wins_over_the_default),
        cmocka_unit_test(test_draws_follow_their_distribution),
        cmocka_unit_test(test_a_bodys_draws_ignore_other_bodies_spreads),
        cmocka_unit_test(test_a_start_drawn_into_a_wall_is_settled_out),
        cmocka_unit_test(test_a_broken_world_counts_against_the_share),
        cmocka_unit_test(test_drawn_worlds_take_a_free_step_as_they_would_simulate_it),
        cmocka_unit_test(test_once_a_world_arrives_target_controls_head_a_straggler_home),
        cmocka_unit_test(test_a_judged_edit_counts_what_a_play_from_the_start_counts),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
