// PushStateSpace's own allocation, copy, distance and bounds test against OMPL's CompoundStateSpace
// of an SE2 and a velocity space an object (tests/nested_space.hpp), whose answers they must give
// value for value: random states of a disc, a car and an arm among the clutter of every shape
// kind, with headings and coordinates at and beyond their bounds. And the objects' blocks: a copy
// shares them, a write copies the one it changes, and nothing is lost or freed twice.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "loading/loaded_scene.hpp"
#include "paths/replay.hpp"
#include "planning/problem.hpp"
#include "world/reach.hpp"

#include "nested_space.hpp"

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
            const auto reference = nested::space(ls->scene, space);
            const ob::CompoundStateSpace &ompl = *reference;
            assert_true(space.getMaximumExtent() == ompl.getMaximumExtent());
            assert_true(space.getMeasure() == ompl.getMeasure());
            assert_int_equal(space.getDimension(), ompl.getDimension());
            assert_int_equal(space.getSerializationLength(), ompl.getSerializationLength());
            const ob::StateSamplerPtr sampler = space.allocStateSampler();
            const std::size_t live = space.liveStates();
            const ObjectsStateSpace &objects = *space.objectSpace();
            for (int k = 0; k < 2000; ++k)
            {
                ob::State *a = space.allocState(), *b = space.allocState();
                sampler->sampleUniform(a);
                // Push some values to and past the bounds: headings at -pi and pi, coordinates a
                // hair beyond, speeds at their limits.
                ob::State *os = a->as<ob::CompoundState>()->components[space.robot().subspaceCount()];
                for (std::size_t i = 0; i < objects.objectCount(); ++i)
                {
                    double *o = objects.mutableObject(os, i);
                    const double r = next();
                    if (r < 0.05)
                        o[2] = M_PI;
                    else if (r < 0.1)
                        o[2] = -M_PI;
                    else if (r < 0.13)
                        o[0] = ls->scene.workspace.max.x + 2e-16 * (next() < 0.5 ? 1 : 8);
                    else if (r < 0.16)
                        o[1] = ls->scene.workspace.min.y - 2e-16 * (next() < 0.5 ? 1 : 8);
                    else if (r < 0.19)
                        o[5] = ls->scene.physics.maxAngularSpeed * (next() < 0.5 ? 1.0 : 1.0 + 1e-9);
                }
                space.copyState(b, a);
                assert_true(values(space, a) == values(space, b));
                ob::State *c = ompl.allocState(), *d = ompl.allocState();
                nested::carry(space, a, ompl, c);
                assert_true(values(space, a) == values(ompl, c));
                const bool own = space.satisfiesBounds(a), theirs = ompl.satisfiesBounds(c);
                assert_int_equal(own, theirs);
                // OMPL's own answers through the objects' space (it delegates to an object's SE2 and
                // velocity spaces), and the generic compound's.
                assert_int_equal(space.ob::CompoundStateSpace::satisfiesBounds(a), theirs);
                if (own)  // OMPL's SO2 distance asserts its bounds
                {
                    sampler->sampleUniform(b);
                    nested::carry(space, b, ompl, d);
                    const double fast = space.distance(a, b), slow = ompl.distance(c, d);
                    assert_memory_equal(&fast, &slow, sizeof fast);
                    assert_true(std::fabs(space.ob::CompoundStateSpace::distance(a, b) - slow) <= 1e-12 * slow);
                    assert_int_equal(space.validSegmentCount(a, b), ompl.validSegmentCount(c, d));
                    // Bounds enforced and states interpolated as OMPL does them.
                    space.interpolate(a, b, 0.37, b);
                    ompl.interpolate(c, d, 0.37, d);
                    assert_true(values(space, b) == values(ompl, d));
                }
                space.enforceBounds(a);
                ompl.enforceBounds(c);
                assert_true(values(space, a) == values(ompl, c));
                outside += !own;
                ++checked;
                ompl.freeState(c);
                ompl.freeState(d);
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
    /// The disc among clutter_fixtures' crowd of `columns` by `rows` groups of objects.
    std::shared_ptr<const LoadedScene> crowdOfDiscs(int columns, int rows)
    {
        using namespace clutter;
        std::string room;
        const std::string objects = crowd(columns, rows, room);
        return loadScene(R"({"format": "kpmp-scene", "version": 1, "name": "crowd", "workspace": )" + room +
                             R"(, "robot": )" + kDisc + R"(, "movable": )" + objects +
                             R"(, "goal": {"position": [1, 1], "tolerance": 0.2}})",
                         ".");
    }

    /// A copy shares every block; writing one object copies its block alone; the blocks are freed
    /// with the last state that holds them, but those shared by many states, which the space keeps
    /// (the root's among them); a thousand objects' tree of copies that each move one object costs
    /// a block a state, not a thousand objects.
    void test_copies_share_what_did_not_change(void **)
    {
        const auto ls = crowdOfDiscs(9, 8);  // 432 objects
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const PushStateSpace &space = problem.space();
        const ObjectsStateSpace &blocks = *space.objectSpace();
        const std::size_t n = blocks.objectCount(), perState = (n + ObjectsStateSpace::kBlock - 1) / ObjectsStateSpace::kBlock;
        assert_true(n > 400);
        const std::size_t before = blocks.liveBlocks(), keptBefore = blocks.keptBlocks();
        WorldState w;
        problem.startState(w);
        ob::State *root = space.allocState();
        space.write(w, root);
        assert_int_equal(blocks.liveBlocks(), before + perState);
        std::vector<ob::State *> tree{root};
        for (int k = 0; k < 1000; ++k)
        {
            ob::State *s = space.allocState();
            space.copyState(s, tree[static_cast<std::size_t>(k) / 2]);
            WorldState v;
            space.read(s, v);
            v.object(static_cast<std::size_t>(k * 37) % n).pose.x += 0.01;
            v.object(static_cast<std::size_t>(k * 37) % n).vx = 0.5;
            space.write(v, s);
            WorldState back;
            space.read(s, back);
            assert_true(stateDeviation(back, v) == 0.0);
            tree.push_back(s);
        }
        // One block of its own a state (the one its write changed), the others shared.
        assert_int_equal(blocks.liveBlocks(), before + perState + 1000);
        WorldState v;
        space.read(tree[1], v);
        assert_true(v.object(0).vx == 0.5);
        space.read(tree[0], v);
        assert_true(v.object(0).vx == 0.0);  // the parent kept its values
        // Blocks shared by many states are kept by the space, the others freed with their last state.
        const std::size_t kept = blocks.keptBlocks() - keptBefore;
        assert_true(kept >= perState);  // the root's, shared by every state
        for (ob::State *s : tree)
            space.freeState(s);
        assert_int_equal(blocks.liveBlocks(), before + kept);
        assert_int_equal(blocks.keptBlocks(), keptBefore + kept);
    }
    /// What the space remembers of a block (that it is in bounds; that a WorldState holds its rows
    /// already) follows every write: a state written after an answer is answered anew, a copy that
    /// shares the block shares the answer, and a read that skips blocks gives what a full read
    /// gives, through writes in place, copies and states of another layout.
    void test_remembered_answers_follow_writes(void **)
    {
        const auto ls = crowdOfDiscs(3, 8);
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const PushStateSpace &space = problem.space();
        const ObjectsStateSpace &blocks = *space.objectSpace();
        const std::size_t n = blocks.objectCount();
        assert_true(n > 2 * ObjectsStateSpace::kBlock);
        WorldState w;
        problem.startState(w);
        ob::State *a = space.allocState(), *b = space.allocState();
        space.write(w, a);
        assert_true(space.satisfiesBounds(a));
        space.copyState(b, a);
        assert_true(space.satisfiesBounds(b));  // shared blocks, shared answer
        ob::State *ob = b->as<ob::CompoundState>()->components[space.robot().subspaceCount()];
        const std::size_t last = n - 1;
        blocks.mutableObject(ob, last)[0] = ls->scene.workspace.max.x + 1.0;
        assert_false(space.satisfiesBounds(b));
        assert_true(space.satisfiesBounds(a));  // the parent's block was not written
        blocks.mutableObject(ob, last)[0] = w.object(last).pose.x;
        assert_true(space.satisfiesBounds(b));
        // Written in place (the block is b's own by now) after an answer: answered anew.
        blocks.mutableObject(ob, last)[5] = ls->scene.physics.maxAngularSpeed * 2.0;
        assert_false(space.satisfiesBounds(b));
        blocks.mutableObject(ob, last)[5] = 0.0;

        // Reads that skip what they hold, against full reads, over a walk of copies and writes.
        ObjectsStateSpace::RowsSeen seen;
        WorldState skipping, full;
        std::size_t movedSome = 0;  // reads with objects off the rest index
        std::vector<ob::State *> states{a, b};
        for (int k = 0; k < 300; ++k)
        {
            ob::State *from = states[static_cast<std::size_t>(k * 7) % states.size()];
            if (k % 3 == 0)  // a new state: a copy with one object moved
            {
                ob::State *s = space.allocState();
                space.copyState(s, from);
                ob::State *os = s->as<ob::CompoundState>()->components[space.robot().subspaceCount()];
                blocks.mutableObject(os, static_cast<std::size_t>(k * 13) % n)[1] += 0.001;
                states.push_back(s);
                from = s;
            }
            else if (k % 3 == 1)  // written in place, after it was read
            {
                ob::State *os = from->as<ob::CompoundState>()->components[space.robot().subspaceCount()];
                space.read(from, skipping, seen);
                blocks.mutableObject(os, static_cast<std::size_t>(k * 5) % n)[3] = 0.001 * k;
            }
            space.read(from, skipping, seen);
            space.read(from, full);
            assert_int_equal(skipping.bodies.size(), full.bodies.size());
            assert_memory_equal(skipping.bodies.data(), full.bodies.data(), full.bodies.size() * sizeof(BodyState));
            std::vector<std::size_t> offRest;
            objectsOffRest(ls->geometry->rest(), full, offRest);
            assert_true(seen.offRestList == offRest);  // what the reach bound would find looking at each
            std::vector<std::size_t> offScene;
            objectsOffScene(ls->geometry->rest(), full, offScene);
            assert_true(seen.offSceneList == offScene);
            // The projection's sum over those objects alone is the sum over every object, bit for bit.
            const double everyObject = space.objectDisplacement(full), listed = space.objectDisplacement(full, &offScene);
            assert_memory_equal(&everyObject, &listed, sizeof(double));
            movedSome += !offRest.empty();
        }
        assert_true(movedSome > 100);
        // A WorldState of another layout (fewer bodies) read into: every block is copied.
        skipping.bodies.resize(1);
        space.read(a, skipping, seen);
        space.read(a, full);
        assert_memory_equal(skipping.bodies.data(), full.bodies.data(), full.bodies.size() * sizeof(BodyState));
        for (ob::State *s : states)
            space.freeState(s);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_own_states_answer_as_ompl_does),
        cmocka_unit_test(test_a_start_facing_west_is_within_bounds),
        cmocka_unit_test(test_copies_share_what_did_not_change),
        cmocka_unit_test(test_remembered_answers_follow_writes),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
