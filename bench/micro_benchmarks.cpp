// Micro-benchmarks of the hot path (Google Benchmark): one propagation step
// per scene and for 1 to 32 pushed boxes, the reasoning per expansion, the
// validity check, the pieces of a propagation (world build, Box2D stepping),
// memory per tree state, and the share of a solve spent inside Box2D.
#include <malloc.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include <benchmark/benchmark.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "world/physics_world.hpp"
#include "loading/loaded_scene.hpp"
#include "session/planner_session.hpp"
#include "planning/problem.hpp"

namespace oc = ompl::control;
using namespace kpmp;

namespace
{
    std::shared_ptr<const LoadedScene> bundled(const std::string &name)
    {
        return loadSceneFile(std::string(KPMP_SOURCE_DIR "/scenes/") + name);
    }

    /// n boxes in a row, the disc robot pressed against the first.
    /// A row of n boxes 5 cm apart, the robot touching the first.
    std::shared_ptr<const LoadedScene> boxes(int n, bool culling = true)
    {
        std::ostringstream s;
        s << R"({"format": "kpmp-scene", "version": 1, "name": "boxes", "workspace": {"min": [0, 0], "max": [60, 4]},
          "physics": {"culling": ")" << (culling ? "on" : "off") << R"("},
          "robot": {"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12], "max_force": 40,
                    "max_speed": 4, "start": [0.79, 2]}, "movable": [)";
        for (int i = 0; i < n; ++i)
            s << (i ? "," : "") << R"({"name": "b)" << i << R"(", "shape": {"type": "box", "width": 0.4, "depth": 0.4},
              "pose": [)" << 1.2 + 0.45 * i << R"(, 2], "mass": 1, "ground_friction": 0.5, "class": "free"})";
        s << R"(], "goal": {"position": [59, 2], "tolerance": 0.3}})";
        return loadScene(s.str(), ".");
    }

    struct Bench
    {
        std::shared_ptr<const LoadedScene> ls;
        Problem problem;
        ompl::base::State *from, *to;
        oc::Control *control;

        Bench(std::shared_ptr<const LoadedScene> scene, kpmp_mode mode)
          : ls(std::move(scene)), problem(ls->scene, *ls->geometry, *ls->reasoner, mode, 1, 10, 1)
        {
            const auto &si = problem.si();
            from = si->allocState();
            to = si->allocState();
            control = si->allocControl();
            WorldState w;
            problem.startState(w);
            problem.space().write(w, from);
            double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
            for (unsigned i = 0; i < si->getControlSpace()->getDimension(); ++i)
                u[i] = 0.5;
            u[0] = 0.0;
        }
        ~Bench()
        {
            problem.si()->freeState(from);
            problem.si()->freeState(to);
            problem.si()->freeControl(control);
        }
        void propagate()
        {
            problem.si()->getStatePropagator()->propagate(from, control, problem.si()->getPropagationStepSize(), to);
        }
    };

    void propagateScene(benchmark::State &state, const char *scene, kpmp_mode mode)
    {
        Bench b(bundled(scene), mode);
        for (auto _ : state)
            b.propagate();
        state.counters["box2d_steps"] = b.ls->scene.physics.stepsPerPropagation;
    }

    void BM_PropagateStep_Holonomic_Kappa(benchmark::State &s)
    {
        propagateScene(s, "holonomic-push.json", KPMP_MODE_KAPPA);
    }
    void BM_PropagateStep_Holonomic_Plain(benchmark::State &s)
    {
        propagateScene(s, "holonomic-push.json", KPMP_MODE_PLAIN);
    }
    void BM_PropagateStep_Car_Kappa(benchmark::State &s)
    {
        propagateScene(s, "car-push.json", KPMP_MODE_KAPPA);
    }
    void BM_PropagateStep_Arm_Kappa(benchmark::State &s)
    {
        propagateScene(s, "arm-push.json", KPMP_MODE_KAPPA);
    }

    void BM_PropagateStep_Boxes(benchmark::State &state)
    {
        Bench b(boxes(static_cast<int>(state.range(0))), KPMP_MODE_KAPPA);
        for (auto _ : state)
            b.propagate();
    }

    void BM_PropagateStep_BoxesNoCulling(benchmark::State &state)
    {
        Bench b(boxes(static_cast<int>(state.range(0)), false), KPMP_MODE_KAPPA);
        for (auto _ : state)
            b.propagate();
    }

    /// The two halves of a propagation: building the fresh world, and stepping it.
    void BM_WorldBuild_Holonomic(benchmark::State &state)
    {
        Bench b(bundled("holonomic-push.json"), KPMP_MODE_KAPPA);
        WorldState w;
        b.problem.space().read(b.from, w);
        for (auto _ : state)
        {
            PhysicsWorld world(b.ls->scene, *b.ls->geometry, w);
            benchmark::DoNotOptimize(&world);
        }
    }
    void BM_WorldBuildAndStep_Holonomic(benchmark::State &state)
    {
        Bench b(bundled("holonomic-push.json"), KPMP_MODE_KAPPA);
        WorldState w;
        b.problem.space().read(b.from, w);
        const StepDecision d = b.problem.decide(w, b.control->as<oc::RealVectorControlSpace::ControlType>()->values);
        for (auto _ : state)
        {
            PhysicsWorld world(b.ls->scene, *b.ls->geometry, w);
            world.run(d.actuation, b.ls->scene.physics.stepsPerPropagation);
        }
    }

    /// The reasoning process on the state being expanded: the robot pushing the blue cube.
    void BM_Reason_HolonomicContact(benchmark::State &state)
    {
        Bench b(bundled("holonomic-push.json"), KPMP_MODE_KAPPA);
        WorldState w;
        b.problem.space().read(b.from, w);
        w.bodies[0].pose.x = 5.0 - 0.3 - 0.2;
        w.bodies[0].pose.y = 2.0;
        for (auto _ : state)
            benchmark::DoNotOptimize(b.problem.reasoner().reason(w));
    }

    void BM_ValidityCheck_Holonomic(benchmark::State &state)
    {
        Bench b(bundled("holonomic-push.json"), KPMP_MODE_KAPPA);
        for (auto _ : state)
            benchmark::DoNotOptimize(b.problem.si()->isValid(b.from));
    }

    void BM_MemoryPerTreeState(benchmark::State &state)
    {
        for (auto _ : state)
        {
            Bench b(bundled(state.range(0) == 0 ? "holonomic-push.json" : state.range(0) == 1 ? "car-push.json"
                                                                                               : "arm-push.json"),
                    KPMP_MODE_KAPPA);
            constexpr int kStates = 10000;
            std::vector<ompl::base::State *> states;
            const std::size_t before = mallinfo2().uordblks;
            for (int i = 0; i < kStates; ++i)
                states.push_back(b.problem.si()->allocState());
            const std::size_t after = mallinfo2().uordblks;
            for (ompl::base::State *s : states)
                b.problem.si()->freeState(s);
            state.counters["bytes_per_state"] = static_cast<double>(after - before) / kStates;
        }
    }

    /// n boxes on a grid 0.6 m apart in a square room, the disc at a corner.
    std::shared_ptr<const LoadedScene> grid(int n)
    {
        const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
        const double room = 0.6 * side + 2.0;
        std::ostringstream s;
        s << R"({"format": "kpmp-scene", "version": 1, "name": "grid", "workspace": {"min": [0, 0], "max": [)" << room
          << ", " << room << R"(]}, "robot": {"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12],
          "max_force": 40, "max_speed": 4, "start": [0.5, 0.5]}, "movable": [)";
        for (int i = 0; i < n; ++i)
            s << (i ? "," : "") << R"({"name": "b)" << i << R"(", "shape": {"type": "box", "width": 0.3, "depth": 0.3},
              "pose": [)" << 1.5 + 0.6 * (i % side) << ", " << 1.5 + 0.6 * (i / side)
              << R"(, 0], "mass": 1, "ground_friction": 0.5, "class": "free"})";
        s << R"(], "goal": {"position": [)" << room - 0.5 << ", " << room - 0.5 << R"(], "tolerance": 0.3}})";
        return loadScene(s.str(), ".");
    }

    /// Memory per tree state among n objects, as a tree grows it: each state a copy of an earlier
    /// one with one object moved (what a push does), so what it costs beyond its parent's blocks.
    void BM_MemoryPerTreeStateAmongObjects(benchmark::State &state)
    {
        const auto ls = grid(static_cast<int>(state.range(0)));
        for (auto _ : state)
        {
            Bench b(ls, KPMP_MODE_PLAIN);
            const PushStateSpace &space = b.problem.space();
            constexpr int kStates = 10000;
            std::vector<ompl::base::State *> states{b.from};
            WorldState w;
            const std::size_t before = mallinfo2().uordblks;
            for (int i = 0; i < kStates; ++i)
            {
                ompl::base::State *s = space.allocState();
                space.copyState(s, states[static_cast<std::size_t>(i) / 2]);
                space.read(s, w);
                w.object(static_cast<std::size_t>(i * 37) % w.objectCount()).pose.x += 0.01;
                space.write(w, s);
                states.push_back(s);
            }
            const std::size_t after = mallinfo2().uordblks;
            for (std::size_t i = 1; i < states.size(); ++i)
                space.freeState(states[i]);
            state.counters["bytes_per_state"] = static_cast<double>(after - before) / kStates;
        }
    }

    /// A whole solve, and the share of it the propagations' Box2D work takes
    /// (propagations x the build-and-step cost measured beside it).
    void BM_SolveShareInBox2D(benchmark::State &state)
    {
        const auto ls = bundled("holonomic-push.json");
        Bench b(ls, KPMP_MODE_KAPPA);
        WorldState w;
        b.problem.space().read(b.from, w);
        const StepDecision d = b.problem.decide(w, b.control->as<oc::RealVectorControlSpace::ControlType>()->values);
        constexpr int kCalls = 2000;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < kCalls; ++i)
        {
            PhysicsWorld world(ls->scene, *ls->geometry, w);
            world.run(d.actuation, ls->scene.physics.stepsPerPropagation);
        }
        const double perPropagation = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kCalls;
        for (auto _ : state)
        {
            PlannerSettings settings;
            settings.planner = "kpiece";
            settings.seed = static_cast<std::uint32_t>(state.range(0));
            settings.timeLimit = 30.0;
            PlannerSession session(ls, settings);
            const Solution s = session.solve();
            state.counters["planning_s"] = s.planningTime;
            state.counters["propagations"] = static_cast<double>(s.propagations);
            state.counters["box2d_share"] = s.propagations * perPropagation / s.planningTime;
        }
    }
}  // namespace

BENCHMARK(BM_PropagateStep_Holonomic_Kappa);
BENCHMARK(BM_PropagateStep_Holonomic_Plain);
BENCHMARK(BM_PropagateStep_Car_Kappa);
BENCHMARK(BM_PropagateStep_Arm_Kappa);
BENCHMARK(BM_PropagateStep_Boxes)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64);
BENCHMARK(BM_PropagateStep_BoxesNoCulling)->Arg(1)->Arg(64);
BENCHMARK(BM_WorldBuild_Holonomic);
BENCHMARK(BM_WorldBuildAndStep_Holonomic);
BENCHMARK(BM_Reason_HolonomicContact);
BENCHMARK(BM_ValidityCheck_Holonomic);
BENCHMARK(BM_MemoryPerTreeState)->Arg(0)->Arg(1)->Arg(2)->Iterations(1);
BENCHMARK(BM_MemoryPerTreeStateAmongObjects)->Arg(10)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveShareInBox2D)->Arg(1)->Arg(2)->Arg(3)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
