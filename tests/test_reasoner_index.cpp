// The reasoning process among many objects reads the scene's rest index for its occupancy tests
// (knowledge/reasoner_neighbours.cpp); its answers must be those of a loop over every object, to
// the bit: location, region, range, touches and every region's activity, along random pushes
// through a crowd of 432 objects (disc and car), where pushed objects leave the index; and the
// validity checker, which reads the same, judges an object the index still holds that breaks a rule.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

#include "clutter_fixtures.hpp"
#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    bool sameKappa(const Kappa &a, const Kappa &b)
    {
        return a.location == b.location && a.contactObject == b.contactObject && a.contactRegion == b.contactRegion &&
               a.nearObject == b.nearObject && a.nearRegion == b.nearRegion && a.contactVertex == b.contactVertex &&
               a.range.min == b.range.min && a.range.max == b.range.max;
    }

    void test_the_index_answers_as_every_object(void **)
    {
        using namespace clutter;
        std::string room;
        const std::string objects = crowd(9, 8, room);
        std::size_t states = 0, nearOrTouching = 0, regionsCompared = 0, withMoved = 0, invalid = 0;
        for (const std::string *robot : {&kDisc, &kCar})
        {
            const std::string json = R"({"format": "kpmp-scene", "version": 1, "name": "crowd", "workspace": )" + room +
                                     R"(, "robot": )" + *robot + R"(, "movable": )" + objects +
                                     R"(, "goal": {"position": [1, 1], "tolerance": 0.2}})";
            const auto indexed = loadScene(json, ".");
            const auto looped = loadScene(json, ".");
            looped->reasoner->indexObjectsFrom(std::numeric_limits<std::size_t>::max());
            const Reasoner &a = *indexed->reasoner, &b = *looped->reasoner;
            Problem problem(indexed->scene, *indexed->geometry, a, KPMP_MODE_KAPPA, 1, 10, 1);
            const auto *checker =
                static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
            // The rules over every object, to compare the checker's look at those near the tool with.
            Problem loopedProblem(looped->scene, *looped->geometry, b, KPMP_MODE_KAPPA, 1, 10, 1);
            const auto *loopedChecker =
                static_cast<const PhysicsValidityChecker *>(loopedProblem.si()->getStateValidityChecker().get());
            ompl::base::State *stored = problem.si()->allocState(), *loopedStored = loopedProblem.si()->allocState();
            const RobotModel &model = indexed->geometry->robot();
            const ompl::base::RealVectorBounds bounds = model.controlBounds();
            const unsigned dims = problem.controlDimension();
            std::uint64_t lcg = 0x2545F4914F6CDD1Dull;
            const auto next = [&lcg] {
                lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
                return static_cast<double>(lcg >> 11) / 9007199254740992.0;
            };
            WorldState w, to;
            int left = 0;
            for (int k = 0; k < 1500; ++k)
            {
                if (left == 0)
                {
                    problem.startState(w);
                    model.placeTool(w, {12.4 + 10.5 * (2 * next() - 1), 11.1 + 9.5 * (2 * next() - 1)},
                                    2 * M_PI * next());
                    problem.space().settle(w);
                    if (!checker->forbiddenTouch(w).empty())
                        continue;
                    left = 30;
                }
                --left;
                ++states;
                const Kappa ka = a.reason(w), kb = b.reason(w);
                assert_true(sameKappa(ka, kb));
                // Where the knowledge aims: the goal's band, and the band that looks for an object in the way.
                for (double selector : {0.1, 0.5})
                    assert_true(a.aim(w, ka, selector, indexed->scene.goal.position) ==
                                b.aim(w, kb, selector, looped->scene.goal.position));

                nearOrTouching += ka.location != KPMP_LOCATION_MOVE;
                const Pose &tool = w.robot().pose;
                bool moved = false;
                for (std::size_t i = 0; i < w.objectCount(); ++i)
                {
                    const Pose &o = w.object(i).pose, &at = indexed->scene.movable[i].pose;
                    moved = moved || std::hypot(o.x - at.x, o.y - at.y) > 2 * RestIndex::kSlack;  // out of the index
                    assert_int_equal(static_cast<int>(a.touch(w, i)), static_cast<int>(b.touch(w, i)));
                    if (std::hypot(o.x - tool.x, o.y - tool.y) > 1.5)
                        continue;
                    const RegionActivity ra = a.regions(w, i), rb = b.regions(w, i);
                    assert_true(ra.occupied == rb.occupied && ra.active == rb.active && ra.constrained == rb.constrained);
                    ++regionsCompared;
                }
                withMoved += moved;
                double u[kMaxControlDimension];
                for (unsigned d = 0; d < dims; ++d)
                    u[d] = d < bounds.low.size() ? bounds.low[d] + (bounds.high[d] - bounds.low[d]) * next() : next();
                const StepOutcome out = step(problem, w, u, indexed->scene.physics.stepsPerPropagation, to);
                // The validity checker on the step's end: its message, and its answer on the stored
                // state (whose read lists the objects off the rest index).
                const std::string why = checker->whyInvalid(to);
                assert_string_equal(why.c_str(), loopedChecker->whyInvalid(to).c_str());
                problem.space().write(to, stored);
                loopedProblem.space().write(to, loopedStored);
                assert_int_equal(checker->isValid(stored), loopedChecker->isValid(loopedStored));
                invalid += !why.empty();
                if (out.forbiddenOnTheWay || !why.empty())
                    left = 0;
                else
                    w = to;
            }
            problem.si()->freeState(stored);
            loopedProblem.si()->freeState(loopedStored);
        }
        print_message("%zu states (%zu near or touching an object, %zu with an object pushed out of the index, %zu "
                      "invalid), %zu regions compared\n",
                      states, nearOrTouching, withMoved, invalid, regionsCompared);
        assert_true(nearOrTouching > 200);
        assert_true(withMoved > 100);
        assert_true(regionsCompared > 2000);
        assert_true(invalid > 0);
    }

    void test_a_held_object_that_breaks_a_rule_is_judged(void **)
    {
        // Among 40 boxes (the index is read), a slider turned 0.18 rad at rest, and a small box
        // beside the workspace's edge moved 1.65 cm across it: the rest index still holds both
        // (within its 2 cm slack), yet the one has turned past its 0.15 rad and the other left.
        std::string movable = "[";
        for (int k = 0; k < 40; ++k)
            movable += R"({"name": "box_)" + std::to_string(k) + R"(", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": [)" +
                       std::to_string(1.0 + 0.3 * (k % 20)) + ", " + std::to_string(4.0 + 0.3 * (k / 20)) +
                       R"(, 0], "mass": 1.0, "ground_friction": 0.5, "class": "free"}, )";
        movable += R"({"name": "slider", "shape": {"type": "box", "width": 0.1, "depth": 0.1}, "pose": [8, 2, 0],
                       "mass": 1.0, "ground_friction": 0.5, "class": "constrained", "axis": "x"},
                      {"name": "edge", "shape": {"type": "box", "width": 0.02, "depth": 0.02}, "pose": [9.984, 1, 0],
                       "mass": 0.1, "ground_friction": 0.5, "class": "free"}])";
        const std::string json = R"({"format": "kpmp-scene", "version": 1, "name": "held",
          "workspace": {"min": [0, 0], "max": [10, 6]},
          "robot": {"radius": 0.2, "mass": 1.0, "ground_friction": 0.1, "force_range": [0, 5],
                    "max_force": 20, "max_speed": 3, "start": [1, 1]},
          "movable": )" + movable + R"(, "goal": {"position": [9, 5], "tolerance": 0.2}})";
        const auto ls = loadScene(json, ".");
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const auto *checker =
            static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        WorldState w;
        problem.startState(w);
        assert_string_equal(checker->whyInvalid(w).c_str(), "");
        const std::size_t slider = 40, edge = 41;
        w.bodies[w.robotBodies + slider].pose.theta = 0.18;
        assert_true(ls->geometry->rest().holds(slider, w.object(slider)));
        assert_string_equal(checker->whyInvalid(w).c_str(), "constrained object 'slider' turned");
        problem.startState(w);
        w.bodies[w.robotBodies + edge].pose.x = 10.0005;
        assert_true(ls->geometry->rest().holds(edge, w.object(edge)));
        assert_string_equal(checker->whyInvalid(w).c_str(), "object 'edge' left the workspace");
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_the_index_answers_as_every_object),
        cmocka_unit_test(test_a_held_object_that_breaks_a_rule_is_judged),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
