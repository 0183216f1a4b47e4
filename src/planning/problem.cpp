#include "planning/problem.hpp"

#include <algorithm>
#include <cmath>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "planning/goal.hpp"
#include "planning/propagator.hpp"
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
        // Setting up the state space constructs RNGs (OMPL's random projections
        // of the velocity subspaces) that draw from the process-wide seed
        // generator: never while another thread builds a planner from it.
        std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
        // Plain mode has no knowledge of which object is pushed, so its one range
        // must be wide enough for the heaviest movable object from the start.
        double heaviest = 0.0;
        for (const MovableObject &m : scene.movable)
            heaviest = std::max(heaviest, m.groundFriction * m.mass * scene.physics.gravity);
        plainRange_ = {scene.robot.forceMin, std::min(scene.robot.maxForce, scene.robot.forceMax + heaviest)};

        space_ = std::make_shared<PushStateSpace>(scene, geometry.robot());
        std::shared_ptr<SeedSequence> seeds = seeds_;
        space_->setStateSamplerAllocator([seeds](const ob::StateSpace *s) -> ob::StateSamplerPtr {
            std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
            return std::make_shared<SeededStateSampler>(s, seeds->next());
        });

        auto controls = std::make_shared<oc::RealVectorControlSpace>(space_, geometry.robot().controlDimension());
        controls->setBounds(geometry.robot().controlBounds());
        controls->setControlSamplerAllocator([seeds](const oc::ControlSpace *cs) -> oc::ControlSamplerPtr {
            std::lock_guard<std::recursive_mutex> lock(rngConstructionMutex());
            return std::make_shared<SeededControlSampler>(cs, seeds->next());
        });

        si_ = std::make_shared<oc::SpaceInformation>(space_, controls);
        si_->setPropagationStepSize(scene.physics.propagationStep());
        si_->setMinMaxControlDuration(static_cast<unsigned>(minControlSteps), static_cast<unsigned>(maxControlSteps));
        si_->setStatePropagator(std::make_shared<KnowledgePropagator>(si_, *this));
        si_->setStateValidityChecker(std::make_shared<PhysicsValidityChecker>(si_, *this));
        si_->setup();
    }

    void Problem::startState(WorldState &out) const
    {
        out = startWorldState(scene_, geometry_.robot());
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

    void Problem::noteStepEnd(const ob::State *result, const WorldState &end, bool touchedFixed) const
    {
        if (touchedFixed)
        {
            lastTouch.problem = this;
            lastTouch.state = result;
            lastTouch.end = end;
        }
        else if (lastTouch.state == result)
            lastTouch.state = nullptr;  // that state now holds a step that touched nothing
    }

    bool Problem::touchedFixedOnTheWay(const ob::State *state, const WorldState &w) const
    {
        // The contents are compared too: OMPL may have copied another state into this memory since.
        return lastTouch.problem == this && lastTouch.state == state && sameBodies(lastTouch.end, w);
    }

    StepDecision Problem::decide(const WorldState &from, const double *u) const
    {
        StepDecision d;
        if (mode_ == KPMP_MODE_KAPPA)
            d.kappa = reasoner_.reason(from);
        else
        {
            d.kappa.location = KPMP_LOCATION_PLAIN;
            d.kappa.range = plainRange_;
        }
        d.actuation = geometry_.robot().actuation(from, d.kappa.range, u);
        return d;
    }
}  // namespace kpmp
