#pragma once
// The reasoning process (paper, Algorithm 2), a pure function of a state:
// UpdateManipulationConstraints (which mRegions are active), ComputeRobotLocation
// (C_move, C_int, contact) and ComputeControlRange. It is always evaluated on
// the state being expanded or propagated, never on a live world, so the tree,
// PathControl::check() and a replay all see the same knowledge.
#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "core/control_range.hpp"
#include "knowledge/manipulation_knowledge.hpp"
#include "world/scene_geometry.hpp"
#include "physics/world_state.hpp"

namespace kpmp
{
    /// Instantiated knowledge kappa for one state.
    struct Kappa
    {
        kpmp_location location = KPMP_LOCATION_MOVE;
        int contactObject = -1;  ///< first object touched, -1 if none
        int nearObject = -1, nearRegion = -1;  ///< the active mRegion the robot is in (C_int)
        ControlRange range;
    };

    /// The state of one object's mRegions in one state of the world.
    struct RegionActivity
    {
        std::vector<char> occupied, active;
        bool constrained = false;  ///< some region is switched off: the object may move along one axis only
    };

    class Reasoner
    {
    public:
        Reasoner(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km);

        /// The hot path: location and control range only, with region
        /// activity evaluated just for the regions the robot stands in.
        Kappa reason(const WorldState &state) const;

        /// UpdateManipulationConstraints for one object.
        RegionActivity regions(const WorldState &state, std::size_t object) const;

        /// May the robot touch `object` in this state? (validity checker F)
        bool contactAllowed(const WorldState &state, std::size_t object) const;

        enum class Touch
        {
            None,            ///< the tool does not touch the object
            Allowed,         ///< it touches it from an active mRegion
            NotManipulable,  ///< it touches an object the knowledge classifies as fixed
            OutsideRegions   ///< it touches it outside the active mRegions
        };
        /// The validity checker's question, with one distance query per object.
        Touch touch(const WorldState &state, std::size_t object) const;

        /// Gap between the robot and movable object `object`, m.
        double robotGap(const WorldState &state, std::size_t object, double cutoff) const;

        const ManipulationKnowledge &knowledge() const
        {
            return km_;
        }

    private:
        bool regionOccupied(const WorldState &state, std::size_t object, std::size_t region) const;
        bool regionActive(const WorldState &state, std::size_t object, std::size_t region) const;
        /// Does the tool face mRegion `region`? True when the point of the
        /// object nearest to the tool lies on that region's face (for a disc,
        /// when its centre is in front of the face; for a box-shaped tool,
        /// where it actually meets the object).
        bool facesRegion(Vec2 nearestLocal, std::size_t object, std::size_t region) const;
        Closest probe(const WorldState &state, std::size_t object, double cutoff) const;

        const Scene &scene_;
        const SceneGeometry &geometry_;
        const ManipulationKnowledge &km_;
        // Per object, per region: the region shrunk a little, as a Box2D shape
        // for overlap tests (a neighbour merely touching its rim does not occupy it).
        std::vector<std::vector<b2PolygonShape>> occupancyShapes_;
        std::vector<std::vector<double>> occupancyRadius_;
        double nearGap_;  ///< gap under which the tool is near an object's face
    };
}  // namespace kpmp
