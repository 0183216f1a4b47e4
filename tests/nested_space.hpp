#pragma once
// What a pushing problem's state space was before its objects shared blocks, and what OMPL's
// CompoundStateSpace makes of it: the robot's subspaces, then an SE2 and a velocity space an
// object, with the same weights and bounds. Its answers are the ones PushStateSpace must give,
// value for value; a state of either is carried into the other by its serialised values (the
// same order in both).
#include <memory>
#include <vector>

#include <ompl/base/StateSpace.h>

#include "planning/push_state_space.hpp"
#include "robot/robot_model.hpp"
#include "scene/scene.hpp"

namespace nested
{
    inline std::shared_ptr<ompl::base::CompoundStateSpace> space(const kpmp::Scene &scene,
                                                                 const kpmp::PushStateSpace &push)
    {
        auto out = std::make_shared<ompl::base::CompoundStateSpace>();
        push.robot().addSubspaces(*out, scene);
        if (const kpmp::ObjectsStateSpace *objects = push.objectSpace())
            for (std::size_t i = 0; i < objects->objectCount(); ++i)
                kpmp::addBodySubspaces(*out, scene, objects->poseWeight(i), objects->velocityWeight());
        out->lock();
        out->setup();
        return out;
    }

    /// `state` of `from` written into `into`'s `to`, value for value.
    inline void carry(const ompl::base::StateSpace &from, const ompl::base::State *state,
                      const ompl::base::StateSpace &into, ompl::base::State *to)
    {
        std::vector<char> bytes(from.getSerializationLength());
        from.serialize(bytes.data(), state);
        into.deserialize(to, bytes.data());
    }
}  // namespace nested
