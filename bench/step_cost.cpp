// What a propagation costs per Box2D step, κ against plain, side by side: for each scene, both
// modes grow a random tree of the same size (a state drawn from the tree, a control drawn
// uniformly from the mode's control space, one propagation told what a search's read of the state
// knows and written over a copy of it, as the propagator's, whose read of that copy from the tree
// is not timed here; a valid end joins the tree), in
// alternating rounds so that both see the same machine. κ holds free-space steps longer and stops
// at a broken rule, so its cost per propagation is not comparable; its cost per Box2D step
// simulated is (the reasoning, the rules checked between steps, and the physics, per step).
//
//   build/bench/step_cost [--rounds R] [--propagations N] [--seed S] [--only kappa|plain] SCENE...
// (--only grows one mode's tree, for a profiler; the table then shows that mode's columns only)
// Prints a table: per mode the median over rounds of µs per propagation, Box2D steps per
// propagation and µs per Box2D step, κ / plain per Box2D step (median of the rounds' ratios),
// the bodies (robot's and objects') a step simulates, κ / plain per body and step (what a step
// costs for the same world: κ's trees push more objects), κ's decision (the reasoning, timed
// again apart) per propagation, and the steps each mode simulated again because culling left out a
// body the step met (world/reach.hpp: the robot's likely travel, then the bound).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include "core/error.hpp"
#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"

using namespace kpmp;

namespace
{
    struct Totals
    {
        double seconds = 0.0;
        double reasoning = 0.0;  ///< of which the step's decision (the reasoning), timed again apart
        long boxSteps = 0;
        long bodySteps = 0;  ///< Box2D steps times the bodies each simulated
        long propagations = 0;
    };

    /// A random tree grown by one mode: its states and its random streams.
    class Grower
    {
    public:
        Grower(const LoadedScene &ls, kpmp_mode mode, std::uint32_t seed)
          : problem_(ls.scene, *ls.geometry, *ls.reasoner, mode, 1, 10, seed), random_(seed)
        {
            Node start;
            problem_.startState(start.state);
            know(start);
            tree_.push_back(std::move(start));
            const auto *controls = problem_.si()->getControlSpace()->as<ompl::control::RealVectorControlSpace>();
            bounds_ = controls->getBounds();
            u_.resize(bounds_.low.size());
            checker_ = static_cast<const PhysicsValidityChecker *>(problem_.si()->getStateValidityChecker().get());
        }

        /// `n` propagations, timed one by one (the drawing of states and controls is not timed).
        Totals grow(int n)
        {
            Totals t;
            const int boxSteps = problem_.scene().physics.stepsPerPropagation;
            for (int k = 0; k < n; ++k)
            {
                const Node &from = tree_[std::uniform_int_distribution<std::size_t>(0, tree_.size() - 1)(random_)];
                for (std::size_t i = 0; i < u_.size(); ++i)
                    u_[i] = std::uniform_real_distribution<double>(bounds_.low[i], bounds_.high[i])(random_);
                // Told what the search's reads of a tree state know (the objects off the rest
                // index and off their scene poses) and written over a copy of the start, as the
                // propagator's step is (planning/propagator.cpp): what a step costs in a search.
                to_.state = from.state;
                StepExtras extras;
                extras.settle = true;
                extras.count = true;
                extras.offRest = &from.offRest;
                extras.offScene = &from.offScene;
                extras.changed = &changed_;
                extras.toHoldsFrom = true;
                const auto t0 = std::chrono::steady_clock::now();
                const StepOutcome out = step(problem_, from.state, u_.data(), boxSteps, to_.state, extras);
                t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                bool valid = !out.forbiddenOnTheWay;
                if (valid)
                {
                    know(to_);  // (not timed: a search's read of the state finds them block by block)
                    const auto t2 = std::chrono::steady_clock::now();
                    const Reasoner::KnownOffRest known(to_.state, to_.offRest);
                    valid = checker_->whyInvalid(to_.state).empty();
                    t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
                }
                t.boxSteps += out.boxSteps;
                t.bodySteps += out.bodySteps;
                const auto t1 = std::chrono::steady_clock::now();
                const StepDecision again = problem_.decide(from.state, u_.data(), &from.offRest);
                t.reasoning += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
                (void)again;
                ++t.propagations;
                if (valid)
                {
                    if (tree_.size() < kMaxTree)
                        tree_.push_back(to_);
                    else
                        tree_[std::uniform_int_distribution<std::size_t>(0, kMaxTree - 1)(random_)] = to_;
                }
            }
            return t;
        }

        const Problem &problem() const
        {
            return problem_;
        }

    private:
        /// A tree state and the lists a search's read of it gives (PushStateSpace::read).
        struct Node
        {
            WorldState state;
            std::vector<std::size_t> offRest, offScene;
        };
        void know(Node &n) const
        {
            objectsOffRest(problem_.geometry().rest(), n.state, n.offRest);
            objectsOffScene(problem_.geometry().rest(), n.state, n.offScene);
        }
        static constexpr std::size_t kMaxTree = 4000;
        Problem problem_;
        std::mt19937 random_;
        ompl::base::RealVectorBounds bounds_{1};
        std::vector<double> u_;
        const PhysicsValidityChecker *checker_ = nullptr;
        std::vector<Node> tree_;
        std::vector<std::size_t> changed_;
        Node to_;
    };

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }
}  // namespace

int main(int argc, char **argv)
{
    int rounds = 7, propagations = 1500;
    std::uint32_t seed = 1;
    std::string only;
    std::vector<std::string> scenes;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        const bool value = i + 1 < argc;
        if (a == "--rounds" && value)
            rounds = std::max(1, std::atoi(argv[++i]));
        else if (a == "--propagations" && value)
            propagations = std::max(1, std::atoi(argv[++i]));
        else if (a == "--only" && value && (std::strcmp(argv[i + 1], "kappa") == 0 || std::strcmp(argv[i + 1], "plain") == 0))
            only = argv[++i];
        else if (a == "--seed" && value)
            seed = static_cast<std::uint32_t>(std::strtoul(argv[++i], nullptr, 10));
        else if (!a.empty() && a[0] == '-')
        {
            std::fprintf(stderr, "step_cost: unknown option %s\nusage: step_cost [--rounds R] [--propagations N] "
                                 "[--seed S] [--only kappa|plain] SCENE...\n", a.c_str());
            return 2;
        }
        else
            scenes.push_back(a);
    }
    if (scenes.empty())
    {
        std::fprintf(stderr, "usage: step_cost [--rounds R] [--propagations N] [--seed S] SCENE...\n");
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::printf("Cost per Box2D step, kappa against plain: %d rounds of %d propagations per mode, seed %u\n\n",
                rounds, propagations, seed);
    std::printf("| scene | kappa us/prop | plain us/prop | kappa steps/prop | plain steps/prop | kappa us/step | "
                "plain us/step | kappa / plain per step | bodies a step kappa / plain | kappa / plain per body-step | "
                "kappa decision us/prop | steps simulated again kappa / plain |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string &path : scenes)
    {
        std::shared_ptr<const LoadedScene> ls;
        try
        {
            ls = loadSceneFile(path);
        }
        catch (const Error &e)
        {
            std::fprintf(stderr, "step_cost: %s: %s\n", path.c_str(), e.what());
            return 2;
        }
        Grower kappa(*ls, KPMP_MODE_KAPPA, seed), plain(*ls, KPMP_MODE_PLAIN, seed);
        std::vector<double> perProp[2], stepsPerProp[2], perStep[2], reasoning[2], bodies[2], perBody[2], ratio,
            bodyRatio;
        for (int r = 0; r < rounds; ++r)
        {
            // Alternating which goes first, so that neither always follows the other.
            Totals t[2];
            if (only == "kappa")
                t[0] = kappa.grow(propagations), t[1].propagations = 1;
            else if (only == "plain")
                t[1] = plain.grow(propagations), t[0].propagations = 1;
            else if (r % 2 == 0)
                t[0] = kappa.grow(propagations), t[1] = plain.grow(propagations);
            else
                t[1] = plain.grow(propagations), t[0] = kappa.grow(propagations);
            for (int m = 0; m < 2; ++m)
            {
                perProp[m].push_back(1e6 * t[m].seconds / t[m].propagations);
                stepsPerProp[m].push_back(static_cast<double>(t[m].boxSteps) / t[m].propagations);
                perStep[m].push_back(1e6 * t[m].seconds / std::max(1L, t[m].boxSteps));
                reasoning[m].push_back(1e6 * t[m].reasoning / t[m].propagations);
                bodies[m].push_back(static_cast<double>(t[m].bodySteps) / std::max(1L, t[m].boxSteps));
                perBody[m].push_back(1e6 * t[m].seconds / std::max(1L, t[m].bodySteps));
            }
            ratio.push_back(perStep[0].back() / perStep[1].back());
            bodyRatio.push_back(perBody[0].back() / perBody[1].back());
        }
        std::printf("| %s | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f | %.1f / %.1f | %.2f | %.1f | %zu / %zu |\n",
                    ls->scene.name.c_str(), median(perProp[0]), median(perProp[1]), median(stepsPerProp[0]),
                    median(stepsPerProp[1]), median(perStep[0]), median(perStep[1]), median(ratio), median(bodies[0]),
                    median(bodies[1]), median(bodyRatio), median(reasoning[0]),
                    kappa.problem().likelyMisses() + kappa.problem().cullingMisses(),
                    plain.problem().likelyMisses() + plain.problem().cullingMisses());
        std::fflush(stdout);
    }
    return 0;
}
