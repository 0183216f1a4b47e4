#pragma once
// A way out of a measured start that no mode accepts. A world kpmp does not own (another
// engine, a robot's) can leave the robot where no plan may begin: a link pressed into a fixed
// body, an arm reaching past the workspace. The robot idling there stays there, so waiting for
// the world to settle and planning again fails every time. So the closed loop first backs the
// robot off: a short push, found by simulating candidates in kpmp's own world from the measured
// start: the tool's force aimed in 16 headings, at a quarter of the way up plain mode's range and
// at its top (for a car, forwards or backwards and steered towards the heading), and for a robot
// with joints each joint's motor alone either way, at a quarter of its limit and at all of it.
//
// Each push is held until the robot stands `clearance` clear of every fixed body (the loop's
// tolerance: the world may depart from kpmp's model by that much, so a robot just out of the
// skins is soon back in them, and every plan from there departs at its first step), or, if that
// push gets no farther in half a second, until a state plain mode accepts and half as long again.
// The robot then idles (no force, no torques) until at rest or `maxRestSteps`, every state
// accepted. The way chosen is the one that ends clear in the fewest Box2D steps, else the shortest
// that ends accepted. Candidates are tried one a call (or as many as the call's time allows), and
// the choice does not depend on how many a call tries; one candidate simulates every body for up
// to half a second and `maxRestSteps` Box2D steps, which a call pays whole.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "loading/live_state.hpp"
#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"

namespace kpmp
{
    class BackOff
    {
    public:
        struct Move
        {
            Actuation actuation;    ///< held for every step of the push
            unsigned steps = 0;     ///< Box2D steps to hold it; then the robot idles
            bool clear = false;     ///< it ends `clearance` clear of every fixed body
        };

        /// From `start`, the measured world as a state of `scene` (the scene derived from it, or,
        /// when none can be, one that holds the same objects: a robot past the workspace has no
        /// scene of its own). `clearance`: the distance from fixed bodies a push aims for, m.
        /// `maxRestSteps`, `restSpeed`: how long, at most, the robot is watched idling after the
        /// push, and the speed (m/s) below which every body counts as at rest.
        BackOff(std::shared_ptr<const LoadedScene> scene, WorldState start, double clearance, unsigned maxRestSteps,
                double restSpeed);

        /// Simulates the next candidate; false once every one has been tried (then best() is final).
        bool tryNext();
        bool done() const
        {
            return next_ >= pushes_.size();
        }
        /// The way chosen (the first candidate on a tie), or none.
        const std::optional<Move> &best() const
        {
            return best_;
        }
        /// Does `measured` still stand where the search began (the tool and every object within
        /// `tolerance`, m)? A push chosen for another world is not applied to this one.
        bool stillAt(const LiveState &measured, double tolerance) const;
        /// The pushes tried.
        std::size_t candidates() const
        {
            return pushes_.size();
        }

    private:
        /// Could a plan start from `w`: the robot wholly inside the workspace, and plain mode's rules kept?
        bool accepted(const WorldState &w) const;
        /// How long to hold `push`, and whether the robot then ends clear; nothing when it never
        /// reaches an accepted state or leaves one while it comes to rest.
        std::optional<Move> simulate(const Actuation &push) const;
        /// Steps of `push` from the start, then idling to rest: is every state after the push
        /// accepted, and how far from fixed bodies does the robot end?
        bool settlesAccepted(const Actuation &push, unsigned steps, double &clearance) const;
        /// The distance from the robot's colliding bodies to the nearest fixed body (up to `cap`).
        double fixedClearance(const WorldState &w, double cap) const;

        std::shared_ptr<const LoadedScene> scene_;
        Problem problem_;  ///< plain mode's rules: what a new plan's start must keep
        WorldState start_;
        unsigned maxPushSteps_, maxRestSteps_;
        double clearance_, restSpeed_;
        std::vector<Actuation> pushes_;  ///< the candidates, in the order they are tried
        std::size_t next_ = 0;
        std::optional<Move> best_;
    };
}  // namespace kpmp
