#pragma once
// One planning problem: a scene in a mode, turned into OMPL's space
// information (state space, control space, propagator, validity checker),
// start state and goal. A planner owns one; a replay builds its own.
#include <array>
#include <atomic>
#include <memory>

#include <ompl/control/SpaceInformation.h>
#include <ompl/base/ProblemDefinition.h>

#include "knowledge/reasoner.hpp"
#include "world/scene_geometry.hpp"
#include "planning/push_state_space.hpp"
#include "planning/robust_worlds.hpp"
#include "planning/seeded_samplers.hpp"
#include "world/physics_world.hpp"

namespace kpmp
{
    /// What one propagation step applies, and why. Every OMPL control planner
    /// samples controls differently (KPIECE1 sampleNext, RRT/EST/PDST/SyclopRRT
    /// sampleTo, SyclopEST sample(c, state), SST sample(c) with no state at
    /// all), so the state-dependent range cannot live in a sampler. Instead a
    /// control is normalised, and the propagator maps it into the range the
    /// reasoning process gives for the state being propagated: every planner
    /// thereby gets the kappa range.
    struct StepDecision
    {
        Actuation actuation;
        Kappa kappa;         ///< location class and range in force
        int hold = 1;        ///< the step lasts hold x steps_per_propagation Box2D steps
        bool directed = false;  ///< the control was aimed by the knowledge (directed sampling)
    };

    /// The one fixed range of a baseline mode (plain, plain-narrow): the
    /// paper's F + the heaviest pushable object's mu*m*g, or the narrowest
    /// range that still pushes that object (docs/metrics.md, "Baselines").
    ControlRange baselineRange(const Scene &scene, const ManipulationKnowledge &km, kpmp_mode mode);

    class Problem
    {
    public:
        /// `reasoner` is the loaded scene's (its occupancy shapes are built once
        /// per scene); it must outlive the problem.
        Problem(const Scene &scene, const SceneGeometry &geometry, const Reasoner &reasoner, kpmp_mode mode,
                int minControlSteps, int maxControlSteps, std::uint32_t samplerSeed);

        const Scene &scene() const
        {
            return scene_;
        }
        kpmp_mode mode() const
        {
            return mode_;
        }
        const ompl::control::SpaceInformationPtr &si() const
        {
            return si_;
        }
        const PushStateSpace &space() const
        {
            return *space_;
        }
        const SceneGeometry &geometry() const
        {
            return geometry_;
        }
        const RobotModel &robot() const
        {
            return geometry_.robot();
        }
        const Reasoner &reasoner() const
        {
            return reasoner_;
        }
        /// How many controls a directed extension (the sampleTo of RRT, EST, PDST and SyclopRRT) tries
        /// towards its target, keeping the one whose end lies nearest (planner parameter
        /// directed_samples; TargetAimedControlSampler). 1 by default. Call before the planner's setup.
        void setDirectedSamples(unsigned k)
        {
            directedSamples_ = k < 1 ? 1 : k;
        }
        /// A new problem definition: start state and goal region.
        ompl::base::ProblemDefinitionPtr makeProblemDefinition() const;
        void startState(WorldState &out) const;

        /// The force and knowledge one propagation step from `from` applies
        /// under normalised control `u` (see step.hpp, which simulates it).
        /// `offRest`, when given: the objects of `from` the rest index does not hold (StepExtras::offRest).
        StepDecision decide(const WorldState &from, const double *u, const std::vector<std::size_t> *offRest = nullptr) const;
        /// Control dimensions: the robot's, and in kappa mode one more, the
        /// selector of directed sampling (below the steering share: aimed).
        unsigned controlDimension() const;
        /// Propagation steps simulated so far (a planner's progress measure).
        std::size_t propagations() const
        {
            return propagations_.load(std::memory_order_relaxed);
        }
        std::uint32_t nextSeed() const
        {
            return seeds_->next();
        }
        /// Counts one propagation step that started where the reasoning placed the robot at `where`.
        void countPropagation(kpmp_location where) const
        {
            propagations_.fetch_add(1, std::memory_order_relaxed);
            byLocation_[static_cast<std::size_t>(where)].fetch_add(1, std::memory_order_relaxed);
        }
        /// Propagation steps that started at location `where` (move, interaction, contact, plain).
        std::size_t propagations(kpmp_location where) const
        {
            return byLocation_[static_cast<std::size_t>(where)].load(std::memory_order_relaxed);
        }
        /// The propagator notes where a step ended and whether a robot body
        /// touched a fixed object or broke a touch rule on the way, so that the
        /// validity checker, which OMPL hands only the end state, does not miss it.
        void noteStepEnd(const ompl::base::State *result, const WorldState &end, bool forbidden) const;
        /// Did the step that wrote `state` (still holding `w`) break a rule part-way?
        bool forbiddenOnTheWay(const ompl::base::State *state, const WorldState &w) const;

        /// The rules a propagation keeps after every Box2D step besides the
        /// fixed-object one (kappa's touch rules), or null (the baselines).
        const StepRule *stepRule() const
        {
            return stepRule_.get();
        }
        /// A step the robot's likely travel culled too much of, simulated again within the bound
        /// (`likely`), or one the bound culled too much of, simulated again in full.
        void countCullingMiss(bool likely) const
        {
            (likely ? likelyMisses_ : cullingMisses_).fetch_add(1, std::memory_order_relaxed);
        }
        std::size_t cullingMisses() const
        {
            return cullingMisses_.load(std::memory_order_relaxed);
        }
        /// Steps simulated again within the bound (countCullingMiss(true)).
        std::size_t likelyMisses() const
        {
            return likelyMisses_.load(std::memory_order_relaxed);
        }

        /// Robust planning: the drawn worlds every propagation simulates beside the nominal one, and
        /// the share of them a valid state and the goal ask for (planning/robust_worlds.hpp). Set
        /// before the search; their start is the problem's.
        void setRobust(std::unique_ptr<RobustWorlds> worlds);
        /// Null without robust planning.
        const RobustWorlds *robust() const
        {
            return robust_.get();
        }

    private:
        const Scene &scene_;
        const SceneGeometry &geometry_;
        kpmp_mode mode_;
        unsigned directedSamples_ = 1;
        const Reasoner &reasoner_;
        ControlRange baselineRange_;  ///< the baselines' one fixed range (unused in kappa mode)
        std::shared_ptr<SeedSequence> seeds_;
        std::shared_ptr<PushStateSpace> space_;
        ompl::control::SpaceInformationPtr si_;
        std::unique_ptr<StepRule> stepRule_;
        std::unique_ptr<RobustWorlds> robust_;
        mutable std::atomic<std::size_t> propagations_{0};
        mutable std::atomic<std::size_t> cullingMisses_{0}, likelyMisses_{0};
        mutable std::array<std::atomic<std::size_t>, 4> byLocation_{};
    };
}  // namespace kpmp
