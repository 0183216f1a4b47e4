#include "planning/problem.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "core/error.hpp"
#include "core/names.hpp"
#include "physics/goal_pose.hpp"
#include "planning/goal.hpp"
#include "planning/propagator.hpp"
#include "planning/straggler_aimed_sampler.hpp"
#include "planning/target_aimed_sampler.hpp"
#include "planning/validity_checker.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kpmp
{
    Problem::Problem(const Scene &scene, const SceneGeometry &geometry, const Reasoner &reasoner, kpmp_mode mode,
                     int minControlSteps, int maxControlSteps, std::uint32_t samplerSeed)
      : scene_(scene)
      , geometry_(geometry)
      , mode_(mode)
      , reasoner_(reasoner)
      , seeds_(std::make_shared<SeedSequence>(samplerSeed))
    {
        if (!isRulesMode(mode))  // kappa-first is several searches, each with a problem of its own mode
            throw Error(KPMP_E_INTERNAL, std::string("a problem in mode ") + modeName(mode));
        // Setting up the state space constructs RNGs (OMPL's random projections
        // of the velocity subspaces) that draw from the process-wide seed
        // generator: never while another thread builds a planner from it.
        std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
        baselineRange_ = baselineRange(scene, reasoner.knowledge(), mode);

        space_ = std::make_shared<PushStateSpace>(scene, geometry, reasoner);
        std::shared_ptr<SeedSequence> seeds = seeds_;
        const PushStateSpace *push = space_.get();  // owns the allocator: outlives it
        space_->setStateSamplerAllocator([seeds, push](const ob::StateSpace *s) -> ob::StateSamplerPtr {
            std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
            if (s == push && push->objectsToPlace() > 0)
                return std::make_shared<PlaceTaskStateSampler>(push, seeds->next());
            return std::make_shared<SeededStateSampler>(s, seeds->next());
        });

        auto controls = std::make_shared<oc::RealVectorControlSpace>(space_, controlDimension());
        ob::RealVectorBounds bounds = geometry.robot().controlBounds();
        if (mode_ == KPMP_MODE_KAPPA)
        {
            bounds.low.push_back(0.0);
            bounds.high.push_back(1.0);
        }
        controls->setBounds(bounds);
        const bool kappa = mode_ == KPMP_MODE_KAPPA;
        controls->setControlSamplerAllocator([seeds, kappa, this](const oc::ControlSpace *cs) -> oc::ControlSamplerPtr {
            std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
            if (kappa)  // its target band is robust planning's (it leaves every control alone without it)
                return std::make_shared<StragglerAimedControlSampler>(cs, seeds->next(), *this);
            return std::make_shared<SeededControlSampler>(cs, seeds->next());
        });

        si_ = std::make_shared<oc::SpaceInformation>(space_, controls);
        si_->setPropagationStepSize(scene.physics.propagationStep());
        si_->setMinMaxControlDuration(static_cast<unsigned>(minControlSteps), static_cast<unsigned>(maxControlSteps));
        si_->setStatePropagator(std::make_shared<KnowledgePropagator>(si_, *this));
        auto checker = std::make_shared<PhysicsValidityChecker>(si_, *this);
        si_->setStateValidityChecker(checker);
        if (mode_ == KPMP_MODE_KAPPA)  // the baselines have no touch rules
            stepRule_ = std::make_unique<TouchRulesOnTheWay>(checker);
        // Read when a planner is set up, after setDirectedSamples. The baselines keep OMPL's default
        // (one random control) unless more are asked for.
        si_->setDirectedControlSamplerAllocator([this](const oc::SpaceInformation *si) -> oc::DirectedControlSamplerPtr {
            const bool kappa = mode_ == KPMP_MODE_KAPPA;
            if (!kappa && directedSamples_ == 1)
                return std::make_shared<oc::SimpleDirectedControlSampler>(si);
            return std::make_shared<TargetAimedControlSampler>(si, *this, directedSamples_, kappa);
        });
        si_->setup();
    }

    ControlRange baselineRange(const Scene &scene, const ManipulationKnowledge &km, kpmp_mode mode)
    {
        // A baseline has no knowledge of which object is pushed, so its one
        // range must push the heaviest one from the start (objects too heavy
        // to push are not what it must push).
        double heaviest = 0.0;
        for (const ObjectKnowledge &o : km.objects)
            if (o.manipulatable())
                heaviest = std::max(heaviest, o.pushForce);
        const RobotKnowledge &r = km.robot;
        if (mode != KPMP_MODE_PLAIN_NARROW)  // the paper's: free-space F plus that object's mu*m*g
            return {r.forceMin, std::min(r.maxForce, r.forceMax + heaviest)};
        if (heaviest == 0.0)  // nothing to push: the free-space range is the narrowest that moves the robot
            return {r.forceMin, r.forceMax};
        // Just above the heaviest object's friction, by the scene's documented margin.
        return {r.forceMin, std::max(r.forceMin, std::min(r.maxForce, (1.0 + scene.planner.narrowMargin) * heaviest))};
    }

    void Problem::startState(WorldState &out) const
    {
        out = startWorldState(scene_, geometry_.robot());
    }

    void Problem::setRobust(std::unique_ptr<RobustWorlds> worlds)
    {
        robust_ = std::move(worlds);
        if (!robust_)
            return;
        WorldState start;
        startState(start);
        space_->settle(start);  // as the tree holds it
        robust_->setStart(*this, start);
    }

    ob::ProblemDefinitionPtr Problem::makeProblemDefinition() const
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
        ob::ScopedState<> start(space_);
        WorldState w;
        startState(w);
        space_->write(w, start.get());
        pdef->addStartState(start);
        pdef->setGoal(std::make_shared<RobotGoal>(si_, *this, seeds_->next()));
        // Only SST optimises; made explicit, its objective is OMPL's default: path length.
        pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si_));
        return pdef;
    }

    namespace
    {
        /// The last step on this thread that touched a fixed object part-way.
        struct TouchedStep
        {
            const Problem *problem = nullptr;
            const ob::State *state = nullptr;
            WorldState end;
        };
        thread_local TouchedStep lastTouch;

        bool sameBodies(const WorldState &a, const WorldState &b)
        {
            if (a.bodies.size() != b.bodies.size())
                return false;
            for (std::size_t i = 0; i < a.bodies.size(); ++i)
            {
                const BodyState &p = a.bodies[i], &q = b.bodies[i];
                if (p.pose.x != q.pose.x || p.pose.y != q.pose.y || p.pose.theta != q.pose.theta || p.vx != q.vx ||
                    p.vy != q.vy || p.w != q.w)
                    return false;
            }
            return true;
        }
    }  // namespace

    void Problem::noteStepEnd(const ob::State *result, const WorldState &end, bool forbidden) const
    {
        if (forbidden)
        {
            lastTouch.problem = this;
            lastTouch.state = result;
            lastTouch.end = end;
        }
        else if (lastTouch.state == result)
            lastTouch.state = nullptr;  // that state now holds a step that touched nothing
    }

    bool Problem::forbiddenOnTheWay(const ob::State *state, const WorldState &w) const
    {
        // The contents are compared too: OMPL may have copied another state into this memory since.
        return lastTouch.problem == this && lastTouch.state == state && sameBodies(lastTouch.end, w);
    }

    StepDecision Problem::decide(const WorldState &from, const double *u, const std::vector<std::size_t> *offRest) const
    {
        StepDecision d;
        const RobotModel &robot = geometry_.robot();
        if (mode_ != KPMP_MODE_KAPPA)
        {
            d.kappa.location = KPMP_LOCATION_PLAIN;
            d.kappa.range = baselineRange_;
            d.actuation = robot.actuation(from, d.kappa.range, u);
            return d;
        }
        std::optional<Reasoner::KnownOffRest> known;  // else the occupancy tests look at every object
        if (offRest)
            known.emplace(from, *offRest);
        d.kappa = reasoner_.reason(from);
        const ReasoningSettings &rs = reasoner_.knowledge().settings;
        // Controls are held long in free space and short near objects.
        d.hold = d.kappa.location == KPMP_LOCATION_MOVE ? rs.freeSpaceHold : 1;
        // Directed sampling: a share of the controls (the selector, the last
        // control dimension, below the share) head where the knowledge points,
        // spread over a cone; the others stay uniform, so every planner stays
        // probabilistically complete. The magnitude still comes from kappa's range.
        const unsigned dims = robot.controlDimension();
        const double selector = u[dims];
        const bool pushing = d.kappa.location == KPMP_LOCATION_INTERACTION ||
                             (d.kappa.location == KPMP_LOCATION_CONTACT && d.kappa.contactRegion >= 0);
        if (rs.selectorBand(selector) == ReasoningSettings::Selector::Knowledge &&
            (pushing || d.kappa.location == KPMP_LOCATION_MOVE))
        {
            // Where in its band the selector falls spreads the heading over the cone.
            const double band = pushing ? rs.steerShare : 0.5 * rs.steerShare;
            const double spread = 2.0 * std::fmod(selector, band) / band - 1.0;
            const Vec2 goal = reasoner_.errand(from);  // the tool's goal, or the place of an object to push
            const double heading = reasoner_.aim(from, d.kappa, selector, goal) + rs.steerCone * spread;
            double aimed[kMaxControlDimension];
            std::copy(u, u + dims, aimed);
            robot.aim(from, heading, aimed);
            d.directed = true;
            d.actuation = robot.actuation(from, d.kappa.range, aimed);
            return d;
        }
        d.actuation = robot.actuation(from, d.kappa.range, u);
        return d;
    }

    unsigned Problem::controlDimension() const
    {
        return geometry_.robot().controlDimension() + (mode_ == KPMP_MODE_KAPPA ? 1u : 0u);
    }
}  // namespace kpmp
