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
#include "knowledge/routes.hpp"
#include "world/scene_geometry.hpp"
#include "physics/world_state.hpp"

namespace kpmp
{
    /// Instantiated knowledge kappa for one state.
    struct Kappa
    {
        kpmp_location location = KPMP_LOCATION_MOVE;
        int contactObject = -1;  ///< first object touched, -1 if none
        int contactRegion = -1;  ///< the active mRegion of contactObject the tool pushes from, -1 if none
        int nearObject = -1, nearRegion = -1;  ///< the active mRegion the robot is in (C_int)
        /// The tool pushes contactObject at a corner, stably (no face region: Reasoner::vertexPush).
        bool contactVertex = false;
        ControlRange range;
    };

    /// What a region of an object is occupied by.
    struct Occupancy
    {
        bool blocked = false;   ///< a fixed body, the workspace edge, an object too heavy to push, the goal's object
        double pushable = 0.0;  ///< mu*m*g of the movable neighbours in it that could be pushed along (chain pushes)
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
        /// `routes`, when given, are another scene's of the same objects and goal list (a stage of
        /// a solve in stages steers as the scene its joined path is replayed in); else they are
        /// built for `scene`.
        Reasoner(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km,
                 std::shared_ptr<const Routes> routes = nullptr);

        /// The hot path: location and control range only, with region
        /// activity evaluated just for the regions the robot stands in.
        Kappa reason(const WorldState &state) const;

        /// UpdateManipulationConstraints for one object.
        RegionActivity regions(const WorldState &state, std::size_t object) const;

        enum class Touch
        {
            None,            ///< the tool does not touch the object
            Allowed,         ///< it touches it from an active mRegion, or at a corner, stably (vertexPush)
            NotManipulable,  ///< it touches an object the knowledge classifies as fixed
            OutsideRegions   ///< it touches it outside the active mRegions
        };
        /// The validity checker's question: a touch is any contact Box2D's solver would act on
        /// (its manifold, skins and corners included, within the contact tolerance).
        Touch touch(const WorldState &state, std::size_t object) const;
        /// touch() for robot body `body` other than the tool (an arm's link): the same rules,
        /// judged on that body's contact with the object.
        Touch bodyTouch(const WorldState &state, std::size_t body, std::size_t object) const;

        /// The gap beyond which Box2D computes no manifold between a robot body and an object:
        /// nearer, a touch is decided by the manifold.
        double touchReach() const
        {
            return touchReach_;
        }

        /// Gap between the robot and movable object `object`, m.
        double robotGap(const WorldState &state, std::size_t object, double cutoff) const;

        const ManipulationKnowledge &knowledge() const
        {
            return km_;
        }
        /// From how many movable objects on the occupancy tests read the scene's rest index
        /// instead of looping over every object (32; the answers are the same either way: tests
        /// set it to compare).
        void indexObjectsFrom(std::size_t count)
        {
            indexFrom_ = count;
        }
        /// The ways the objects to place must travel (empty without goal.place).
        const Routes &routes() const
        {
            return *routes_;
        }
        std::shared_ptr<const Routes> sharedRoutes() const
        {
            return routes_;
        }

        /// Where a directed control heads in `state` (world frame, rad), given
        /// kappa there: along the push direction of the mRegion the tool is in
        /// or pushes from; in free space towards the goal when `selector` is
        /// below half the steering share, else towards the approach side of an
        /// active mRegion of an object standing between the tool and the goal
        /// (the goal when there is none). `goal` is the tool's goal position.
        /// Touching or near an object already in its place (goal.place): away from it.
        double aim(const WorldState &state, const Kappa &kappa, double selector, Vec2 goal) const;

        /// With objects to place (goal.place): the first not yet in its place, or -1 when all are.
        int nextToPlace(const WorldState &state) const;
        /// The index in goal.place of `object` (an object goal.place lists).
        std::size_t placeOf(int object) const;
        /// Where the tool heads in free space: its own goal; with an object to place, the centre of
        /// that object's active mRegion whose push carries it most along its route (Routes).
        Vec2 errand(const WorldState &state) const;

        /// The movable objects that may stand within `reach` of the tool in `state` (every one
        /// that does, every one off the rest index, and some others), in index order: every
        /// object in a scene of fewer than indexObjectsFrom(). The rules and the reasoning about
        /// the tool look at these alone, and answer as a look at every object would.
        void objectsNearTool(const WorldState &state, double reach, std::vector<std::size_t> &out) const;

        /// What occupies region `region` of `object` in `state`.
        Occupancy occupancy(const WorldState &state, std::size_t object, std::size_t region) const;
        /// Is the region usable: neither it nor its opposite blocked, and the
        /// object with what it would push along within the robot's force? For an
        /// object not yet in its place (goal.place) the opposite may be blocked when
        /// the push follows the object's route (pushFollowsRoute).
        /// `ahead`, when given, receives what a push from it drives the object into, where that was
        /// looked at (the region itself not blocked).
        bool regionActive(const WorldState &state, std::size_t object, std::size_t region,
                          Occupancy *ahead = nullptr) const;
        /// Is `object` one to place, not yet in its place, and does a push from `region`
        /// point along its route, within steer_cone?
        bool pushFollowsRoute(const WorldState &state, std::size_t object, std::size_t region) const;
        /// Does the tool face mRegion `region` (it stands in the region: C_int)? For a
        /// face region: the tool's centre lies in front of the face, between its
        /// ends less a margin. For a circle's sector: the object's point nearest
        /// to the tool lies in it.
        bool facesRegion(Vec2 nearestLocal, Vec2 toolLocal, std::size_t object, std::size_t region) const;
        /// Does a touch with contact normal `normalLocal` (from the tool into the
        /// object) at `pointLocal` (the contact points' mean), both in the
        /// object's frame, count for `region`? For a face region the contact lies
        /// on that face, between its ends less a margin, pressing along its
        /// normal: a corner or the end of the face does not count, whatever the
        /// tool's shape. For a circle's sector: the contact lies in it.
        bool touchesRegion(Vec2 normalLocal, Vec2 pointLocal, std::size_t object, std::size_t region) const;

        /// Within its scope (on this thread), every object of `state` that the scene's rest index
        /// may not hold is among `offRest` (ascending): the occupancy tests on `state` read those
        /// and the index instead of looking at every object (objectsNear). The answers are the
        /// same: the tests look at every object that may stand near, and at others no differently.
        class KnownOffRest
        {
        public:
            KnownOffRest(const WorldState &state, const std::vector<std::size_t> &offRest);
            ~KnownOffRest();
            KnownOffRest(const KnownOffRest &) = delete;
            KnownOffRest &operator=(const KnownOffRest &) = delete;

        private:
            const WorldState *state_;
            const std::vector<std::size_t> *offRest_;
        };

    private:
        /// A reasoning call from outside (every public member that tests occupancy opens one):
        /// within it, the objects that moved are found once for the state (objectsNear).
        struct Call
        {
            Call();
            ~Call();
            Call(const Call &) = delete;
            Call &operator=(const Call &) = delete;
        };
        /// The movable objects that may meet `box` in `state` (every one that does, and some that
        /// do not), in index order, from the rest index (knowledge/reasoner_neighbours.cpp).
        void objectsNear(const WorldState &state, const b2AABB &box, std::vector<std::size_t> &out) const;
        /// Calls `body(m)` for those objects (every object in a scene of fewer than
        /// indexObjectsFrom()), in index order, until it returns false; false if it did.
        template <typename Body>
        bool forEachNear(const WorldState &state, const b2AABB &box, Body &&body) const
        {
            const std::size_t n = scene_.movable.size();
            if (n < indexFrom_)  // so few that a loop over every object costs less than the index
            {
                for (std::size_t m = 0; m < n; ++m)
                    if (!body(m))
                        return false;
                return true;
            }
            std::vector<std::size_t> near;
            objectsNear(state, box, near);
            for (std::size_t m : near)
                if (!body(m))
                    return false;
            return true;
        }
        /// regionActive() given what occupies the region itself (`standing`, from occupancy()).
        bool regionActive(const WorldState &state, std::size_t object, std::size_t region, const Occupancy &standing,
                          Occupancy *ahead = nullptr) const;
        /// What occupancy() looks at: the region the robot would stand in, or a slab a few
        /// centimetres deep along the region's face (what the object would be pressed into there).
        enum class Extent
        {
            Region,
            Face
        };
        /// occupancy() `depth` neighbours down a chain push.
        Occupancy occupancy(const WorldState &state, std::size_t object, std::size_t region, int depth,
                            Extent extent) const;
        /// What a push from `region` drives `object` into (nothing when the region has no opposite).
        Occupancy pushedInto(const WorldState &state, std::size_t object, std::size_t region) const;
        /// A region's polygon, or a part of it, as a Box2D shape, in the object's frame.
        struct Part
        {
            b2PolygonShape shape;
            double radius = 0.0;  ///< of the shape's farthest vertex from the object's origin
            Vec2 centre;          ///< the polygon's centre: where the tool heads for the region
        };
        /// The shapes occupancy() tests, per object and region.
        struct RegionShapes
        {
            Part room;  ///< the region shrunk a little: where the tool would stand
            Part face;  ///< a slab a few centimetres deep along the face: what the object touches there
        };
        static Part exactly(const std::vector<Vec2> &polygon);
        /// Shrunk a little towards its centre: a neighbour merely touching its rim does not occupy it.
        static Part shrunk(const std::vector<Vec2> &polygon);

        /// What `object`, pushed along world direction `along`, is pushed into.
        Occupancy aheadOf(const WorldState &state, std::size_t object, Vec2 along, int depth) const;
        Closest probe(const WorldState &state, std::size_t object, double cutoff) const;
        /// The centre (world frame) of `object`'s active mRegion that `alignment` (a callable of a
        /// region index) scores highest; `none` when no region is active. A template: aim() calls
        /// it on the propagation path.
        template <typename Alignment>
        Vec2 bestRegionCentre(const WorldState &state, std::size_t object, const Alignment &alignment,
                              Vec2 none) const;
        /// A touch `c` (toolContact) at a corner of polygon `object`, counting for no face
        /// region, that pushes it stably: the line from the contact point to the object's centre
        /// of mass lies inside the contact's friction cone about the contact normal (quasi-static
        /// pushing: the pusher sticks and the object translates), and nothing stands ahead of the
        /// object along the push that it cannot push along (vertexAhead). `ahead` receives what is
        /// pushed along. Off under the paper rule and for constrained objects.
        bool vertexPush(const WorldState &state, std::size_t object, const ContactPatch &c, Occupancy *ahead) const;
        /// What `object`, moved kPinDepth along world direction `along`, closes on: a fixed body
        /// (or one too heavy, or the goal's object) blocks; a movable one it can push is pushed along.
        Occupancy vertexAhead(const WorldState &state, std::size_t object, Vec2 along) const;
        /// Has `object` a place (goal.place) and is it within its tolerance there (moving or not)?
        bool inPlace(const WorldState &state, int object) const;
        /// The region of `object` the tool faces and may push from, or -1.
        int activeFacedRegion(const WorldState &state, std::size_t object, const Closest &c) const;
        /// Does the tool close on the face of `object`'s region `region` (reasoning.approach_only),
        /// measured where they would meet (`nearestLocal`, the object's point nearest the tool, in
        /// its frame): still relative to the object, or moving into the face (a circle: towards its
        /// centre) within the touch rule's 30°?
        bool approaches(const WorldState &state, std::size_t object, std::size_t region, Vec2 nearestLocal) const;
        /// What a touch `c` of `object` by a robot body is under the rules (touch(), bodyTouch()).
        Touch judged(const WorldState &state, std::size_t object, const ContactPatch &c) const;
        /// Box2D's contact between the tool and `object`, within the contact tolerance.
        ContactPatch toolContact(const WorldState &state, std::size_t object) const;
        /// The region of `object` the tool touches (`c`, from toolContact()) and may push from, or -1;
        /// `ahead` as regionActive's, for that region.
        int activeTouchedRegion(const WorldState &state, std::size_t object, const ContactPatch &c,
                                Occupancy *ahead = nullptr) const;

        const Scene &scene_;
        const SceneGeometry &geometry_;
        const ManipulationKnowledge &km_;
        std::shared_ptr<const Routes> routes_;
        std::vector<std::vector<RegionShapes>> regionShapes_;  ///< per object, per region
        double nearGap_;     ///< gap under which the tool is near an object's face
        std::vector<double> vertexCone_;  ///< per object: cos of the friction cone's half-angle at a corner push; -2: none
        double touchReach_;  ///< gap beyond which Box2D computes no manifold between the tool and an object
        double probeReach_;  ///< the larger of the two: how far reason() looks
        /// Slower than this relative to an object, the tool is still (approaches()): it moves less
        /// than the contact tolerance in a propagation step.
        double stillSpeed_ = 0.0;
        bool approachOnly_ = false;  ///< reasoning.approach_only; off: the paper's C_int, wherever the tool faces a region
        std::size_t indexFrom_ = 32;  ///< indexObjectsFrom()
    };
}  // namespace kpmp
