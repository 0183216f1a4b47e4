#pragma once
// Which bodies one propagation can touch. A robot moving for a fraction of a
// second disturbs only what lies within its reach, so a step builds and
// simulates just those bodies: the robot, every object within a conservative
// bound of where the robot can be (and, in turn, whatever those objects can
// reach), every object already moving, and the fixed bodies any of them can
// meet. Everything else is at rest out of reach and is copied through.
//
// The bound (docs/architecture.md, "Culling"): the robot stays within
// RobotModel::sweep() (its speed, plus what collisions with moving objects
// could add, and the force its actuation applies over the step: the step's
// decision comes before the culling); a point of an object it pushes moves at
// most the object's speed factor (1 + extent / radius of gyration: spin from an
// off-centre push) times as far as its pusher's points after closing the gap,
// plus what it coasts; contact margins are added to every radius. The bound
// decides only the cost: a step that meets a body left out is simulated again
// with every body (world/physics_world.hpp). A propagation first draws the set
// from the robot's likely travel (Reach::Likely: a turning car's rim sweeps the
// arc its steering gives, not a half turn), then, on a miss, from the bound.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/index_marks.hpp"
#include "physics/world_state.hpp"
#include "scene/scene.hpp"
#include "world/rest_index.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    struct SimulatedBodies
    {
        IndexMarks<char> objects;  ///< per movable object: built and stepped
        std::vector<std::size_t> simulatedList;  ///< those objects, ascending
        std::vector<char> fixed;    ///< per fixed object: built
        std::size_t culled = 0;     ///< bodies left out
        /// With culling on: the scene's rest index, and per object whether it stands off its
        /// scene pose or moves (the index does not hold it: RestIndex::holds), those objects in
        /// order (movedList()), and their boxes (skins included) in `boxes`. The propagation looks
        /// the bodies it left out up in the index, and the objects that moved one by one.
        const RestIndex *rest = nullptr;
        IndexMarks<char> moved;
        /// The objects the step simulates, and those off the rest index it leaves out, ascending:
        /// every object a culled run's state may hold off the index.
        std::vector<std::size_t> mayBeOffRest;
        /// The objects of the state not at rest exactly at their scene poses (objectsOffScene's
        /// answer, ascending; with culling on): the others are where the index has them, bit for bit.
        const std::vector<std::size_t> *offScene = nullptr;
        /// Objects' boxes in the state the bound was drawn for, where computed (every moved
        /// object's; others' where `boxStamp` is `stamp`).
        std::vector<b2AABB> boxes;
        std::vector<std::uint32_t> boxStamp;
        std::uint32_t stamp = 0;

        /// Drawn from the robot's likely travel, narrower than the bound's (Reach::Likely).
        bool likely = false;

        /// The objects `moved` flags, ascending.
        const std::vector<std::size_t> &movedList() const
        {
            return moved.marked();
        }
        /// No movable object is simulated: the step moves the robot alone.
        bool noObject() const
        {
            return simulatedList.empty();
        }
    };

    /// The objects of `state` that `rest` does not hold (RestIndex::holds), ascending, into `out`.
    void objectsOffRest(const RestIndex &rest, const WorldState &state, std::vector<std::size_t> &out);
    /// The objects of `state` not at rest exactly at their scene poses (RestIndex::atScenePose),
    /// ascending, into `out`: every object objectsOffRest finds, and those the index holds a little off.
    void objectsOffScene(const RestIndex &rest, const WorldState &state, std::vector<std::size_t> &out);

    /// What a caller already knows of a state's objects (PushStateSpace::read finds both lists as
    /// it reads the state's changed blocks): each saves a look at every object.
    struct KnownObjects
    {
        const std::vector<std::size_t> *offRest = nullptr;   ///< objectsOffRest's answer
        const std::vector<std::size_t> *offScene = nullptr;  ///< objectsOffScene's answer
    };

    /// The bodies a propagation of `seconds` from `state` under the robot's
    /// actuation `a` (constant over the propagation) must simulate. What `known` gives is taken
    /// as the state's; what it leaves out is found by a look at every object.
    /// How far the robot's points may push what they touch (what they touch is bounded either way).
    enum class Reach
    {
        Bound,   ///< RobotModel::Sweep::travel: the step never meets a body left out (but for chains' spin)
        Likely,  ///< Sweep::likelyTravel: fewer bodies; a step that meets one left out is simulated again
    };
    void bodiesInReach(const Scene &scene, const SceneGeometry &geometry, const WorldState &state, double seconds,
                       const Actuation &a, SimulatedBodies &out, KnownObjects known = {}, Reach reach = Reach::Bound);
}  // namespace kpmp
