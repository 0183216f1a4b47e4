#pragma once
// The physics-based state validity checker F (paper, section 5.2). Always
// invalid: leaving the state bounds, exceeding the robot's speed bound,
// touching a fixed object, an object leaving the workspace. In kappa mode also
// invalid: touching a manipulatable object from outside its active mRegions,
// or touching an object too heavy to push.
#include <optional>

#include <ompl/base/StateValidityChecker.h>

#include "planning/problem.hpp"

namespace kpmp
{
    class PhysicsValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        PhysicsValidityChecker(const ompl::base::SpaceInformationPtr &si, const Problem &problem);
        bool isValid(const ompl::base::State *state) const override;

        /// Why a world state is invalid ("" when it is valid), for messages and tests.
        std::string whyInvalid(const WorldState &state) const;
        /// The touches alone: a robot body on a fixed object, and in kappa mode a link other
        /// than the end effector on an object or the tool on an object outside its active
        /// mRegions or too heavy to push ("" when there is none). Where a robot goes decides
        /// these, not how hard it is driven (the robot's limits and the objects' motion are the rest).
        std::string forbiddenTouch(const WorldState &state) const;

        /// The rules a state must keep at every Box2D step, not only at the end
        /// of a propagation, in kappa mode: the touches Box2D reports (only the
        /// tool, only from an active mRegion of a pushable object) and a
        /// constrained object's axis ("" when none breaks).
        std::string brokenTouchRule(const WorldState &state, const std::vector<RobotTouch> &touches) const;
        const ManipulationKnowledge &knowledge() const
        {
            return problem_.reasoner().knowledge();
        }

    private:
        std::string robotBodyTouch(const WorldState &s) const;
        std::string constrainedDrift(const WorldState &s, std::size_t object) const;
        std::string objectTouch(const WorldState &s, std::size_t object) const;
        /// Why robot body `body`, not the tool, may not touch `object` as it does (kappa mode; ""
        /// when it may: reasoning.link_pushes, Reasoner::bodyTouch).
        std::string linkTouch(const WorldState &s, std::size_t body, std::size_t object) const;
        /// What a touch of `object` by `who` ("the robot", "a robot link") that the rules judged `t`
        /// breaks ("" for none).
        std::string touchMessage(const char *who, Reasoner::Touch t, std::size_t object) const;

        const Problem &problem_;
        std::vector<std::size_t> alwaysJudged_;  ///< objects whose rules are judged wherever they stand (whyInvalid)
        std::vector<std::size_t> constrained_;  ///< the constrained objects (the only ones with an axis to keep)
    };

    /// Kappa's touch rules checked after every Box2D step of a propagation
    /// (PhysicsWorld::run): a graze outside the active mRegions part-way ends
    /// the motion there, as touching a fixed object does.
    class TouchRulesOnTheWay : public StepRule
    {
    public:
        explicit TouchRulesOnTheWay(std::shared_ptr<const PhysicsValidityChecker> checker);
        bool everyStep() const override
        {
            // A constrained object may be pushed off its axis by an object the robot pushes.
            return anyConstrained_;
        }
        bool broken(const WorldState &now, const std::vector<RobotTouch> &touches,
                    const std::vector<std::size_t> *offRest) const override
        {
            std::optional<Reasoner::KnownOffRest> known;  // else the occupancy tests look at every object
            if (offRest)
                known.emplace(now, *offRest);
            return !checker_->brokenTouchRule(now, touches).empty();
        }

    private:
        std::shared_ptr<const PhysicsValidityChecker> checker_;
        bool anyConstrained_ = false;
    };
}  // namespace kpmp
