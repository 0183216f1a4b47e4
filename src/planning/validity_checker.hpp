#pragma once
// The physics-based state validity checker F (paper, section 5.2). Always
// invalid: leaving the state bounds, exceeding the robot's speed bound,
// touching a fixed object, an object leaving the workspace. In kappa mode also
// invalid: touching a manipulatable object from outside its active mRegions,
// or touching an object too heavy to push.
#include <ompl/base/StateValidityChecker.h>

#include "planning/problem.hpp"

namespace kpmp
{
    class PhysicsValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        PhysicsValidityChecker(const ompl::base::SpaceInformationPtr &si, const Problem &problem)
          : ompl::base::StateValidityChecker(si), problem_(problem)
        {
        }
        bool isValid(const ompl::base::State *state) const override;

        /// Why a world state is invalid ("" when it is valid), for messages and tests.
        std::string whyInvalid(const WorldState &state) const;
        /// The touches alone: a robot body on a fixed object, and in kappa mode a link other
        /// than the end effector on an object or the tool on an object outside its active
        /// mRegions or too heavy to push ("" when there is none). Where a robot goes decides
        /// these, not how hard it is driven (the robot's limits and the objects' motion are the rest).
        std::string forbiddenTouch(const WorldState &state) const;

    private:
        std::string robotBodyTouch(const WorldState &s) const;
        std::string objectTouch(const WorldState &s, std::size_t object) const;

        const Problem &problem_;
    };
}  // namespace kpmp
