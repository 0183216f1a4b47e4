// PushStateSpace's own allocation, copy and bounds test against OMPL's CompoundStateSpace, whose
// answers they must give value for value: random states of a disc, a car and an arm among the
// clutter of every shape kind, with headings and coordinates at and beyond their bounds.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"

#include "clutter_fixtures.hpp"
#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;
namespace ob = ompl::base;

namespace
{
    /// Every real value of a state, in the order CompoundStateSpace serialises them.
    std::vector<double> values(const ob::StateSpace &space, const ob::State *state)
    {
        std::vector<double> v(space.getSerializationLength() / sizeof(double));
        space.serialize(v.data(), state);
        return v;
    }

    void test_own_states_answer_as_ompl_does(void **)
    {
        using namespace clutter;
        std::uint64_t lcg = 12345;
        const auto next = [&lcg] {
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(lcg >> 11) / 9007199254740992.0;
        };
        std::size_t checked = 0, outside = 0;
        for (const std::string *robot : {&kDisc, &kCar, &kArm})
        {
            const std::string &room = robot == &kArm ? kArmRoom : kRoom;
            const auto ls = loadScene(scene("space", *robot, room, robot == &kArm ? 0.2 : 6, robot == &kArm ? 0.9 : 4), ".");
            Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
            const PushStateSpace &space = problem.space();
            const ob::CompoundStateSpace &ompl = space;
            const ob::StateSamplerPtr sampler = space.allocStateSampler();
            const unsigned first = space.robot().subspaceCount();
            const std::size_t live = space.liveStates();
            for (int k = 0; k < 2000; ++k)
            {
                ob::State *a = space.allocState(), *b = space.allocState();
                sampler->sampleUniform(a);
                // Push some values to and past the bounds: headings at -pi and pi, coordinates a
                // hair beyond, speeds at their limits.
                auto *cs = a->as<ob::CompoundState>();
                for (unsigned i = first; i < space.getSubspaceCount(); i += 2)
                {
                    auto *pose = cs->as<ob::SE2StateSpace::StateType>(i);
                    const double r = next();
                    if (r < 0.05)
                        pose->setYaw(M_PI);
                    else if (r < 0.1)
                        pose->setYaw(-M_PI);
                    else if (r < 0.13)
                        pose->setX(ls->scene.workspace.max.x + 2e-16 * (next() < 0.5 ? 1 : 8));
                    else if (r < 0.16)
                        pose->setY(ls->scene.workspace.min.y - 2e-16 * (next() < 0.5 ? 1 : 8));
                    else if (r < 0.19)
                        cs->as<ob::RealVectorStateSpace::StateType>(i + 1)->values[2] =
                            ls->scene.physics.maxAngularSpeed * (next() < 0.5 ? 1.0 : 1.0 + 1e-9);
                }
                space.copyState(b, a);
                assert_true(values(space, a) == values(space, b));
                ob::State *c = ompl.ob::CompoundStateSpace::allocState();
                ompl.ob::CompoundStateSpace::copyState(c, a);
                assert_true(values(space, a) == values(space, c));
                const bool own = space.satisfiesBounds(a), theirs = ompl.ob::CompoundStateSpace::satisfiesBounds(a);
                assert_int_equal(own, theirs);
                if (own)  // OMPL's SO2 distance asserts its bounds
                    assert_true(space.distance(a, c) == ompl.ob::CompoundStateSpace::distance(a, c));
                outside += !own;
                ++checked;
                ompl.ob::CompoundStateSpace::freeState(c);
                space.freeState(a);
                space.freeState(b);
            }
            assert_int_equal(space.liveStates(), live);  // every state allocated was freed
        }
        print_message("%zu states, %zu outside their bounds\n", checked, outside);
        assert_true(outside > 1000 && outside < checked);  // both answers were asked for
    }
    /// A heading of exactly pi (facing west) given by a user is -pi inside: OMPL's SO2 space holds
    /// [-pi, pi), and a car started facing west was refused as an invalid start.
    void test_a_start_facing_west_is_within_bounds(void **)
    {
        using namespace clutter;
        std::string json = scene("west", kCar, kRoom, 6, 4);
        json.replace(json.find("\"start\": [1, 1, 0]"), std::string("\"start\": [1, 1, 0]").size(),
                     "\"start\": [1, 1, 3.141592653589793]");
        const auto ls = loadScene(json, ".");
        assert_true(ls->scene.robot.start.theta == -M_PI);
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        WorldState w;
        problem.startState(w);
        const PushStateSpace &space = problem.space();
        ob::State *s = space.allocState();
        space.write(w, s);
        assert_true(space.satisfiesBounds(s));
        space.freeState(s);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_own_states_answer_as_ompl_does),
        cmocka_unit_test(test_a_start_facing_west_is_within_bounds),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
