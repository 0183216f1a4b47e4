#pragma once
// Ways across the workspace, on a grid computed once per loaded scene (docs/scene-format.md,
// "Objects to place" and "Tool route"). A straight line to a place behind a wall points into
// the wall; a route goes through the doorway.
// - Where an object to place must travel: for every goal.place entry, the length of the
//   shortest way its centre can take to its place around the bodies that do not move (fixed
//   bodies, objects the knowledge classes as fixed, the workspace's edge). κ's steering pushes
//   along it, KPIECE1's projection and OMPL's goal distance count progress by it.
// - The tool's way to its own goal (reasoning.tool_route): around the same bodies, and around
//   the objects it may push where there is room, each crossed at a cost, so a box that leaves
//   room beside it is gone round and one that fills the way is pushed. κ's free-space
//   steering heads along it, and a box it does not cross is not pushed on (Reasoner::aim).
// - With objects to place and no goal for the tool, the tool's way to each object to place, where
//   it starts (the same setting): κ's steering heads along it until the tool is near the object.
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "knowledge/manipulation_knowledge.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    /// A body a route keeps off, as its shape and pose.
    struct RouteObstacle
    {
        const b2Shape *shape;
        Pose pose;
        double radius;
        b2AABB box;
    };

    class Routes
    {
    public:
        Routes(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km);

        /// How far the centre of goal.place[k]'s object, standing at `p`, must travel to its place, m.
        /// Where no way leads there on the grid: the straight distance.
        double distance(std::size_t k, Vec2 p) const;
        /// Which way to push goal.place[k]'s object from `p`: a unit vector towards a point a
        /// little way down its route (the place itself when it is that near).
        Vec2 way(std::size_t k, Vec2 p) const;

        /// Is there a tool route: reasoning.tool_route on, a goal for the tool that is not attached
        /// to an object (that goal moves with it), and not the paper's rule?
        bool hasTool() const
        {
            return hasTool_;
        }
        /// Which way the tool heads from `p` along its route: a unit vector towards a point
        /// toolLookahead() down it (the goal itself when the rest of the way is straight).
        Vec2 toolWay(Vec2 p) const
        {
            return wayIn(tool_, p);
        }
        /// How far down its route toolWay() aims: the tool's diameter, or two cells.
        double toolLookahead() const
        {
            return tool_.lookahead;
        }

        /// Is there a way for the tool to each object to place (reasoning.tool_route on, objects to
        /// place and no goal for the tool, not the paper's rule)? Each leads to where its object
        /// starts, round the objects the tool need not push, as the tool route does.
        bool hasApproach() const
        {
            return !approach_.empty();
        }
        /// Which way the tool heads from `p` towards where goal.place[k]'s object starts: a unit
        /// vector towards a point toolLookahead() down that way.
        Vec2 approachWay(std::size_t k, Vec2 p) const
        {
            return wayIn(approach_[k], p);
        }
        /// Where goal.place[k]'s object starts (its centre), the end of approachWay(k).
        Vec2 approachEnd(std::size_t k) const
        {
            return approach_[k].place;
        }
        /// How far down approachWay() aims, m.
        double approachLookahead() const
        {
            return approach_.empty() ? 0.0 : approach_.front().lookahead;
        }

        std::size_t size() const
        {
            return fields_.size();
        }

    private:
        struct Field
        {
            std::vector<float> metres;  ///< per cell, row-major; +inf where the centre cannot be
            Vec2 place;
            double lookahead = 0.0;     ///< how far down the route way() aims, m
        };
        /// Bodies a route may cross, each at its cost per metre (1 is free space).
        struct Costly
        {
            std::vector<RouteObstacle> bodies;
            std::vector<float> cost;
        };
        /// The route field to `target` for a centre that needs `clearance` (its narrowest
        /// half-width) and reaches `reach` (its farthest point): closed within `closed` of
        /// `obstacles` (0 for an object to place: a push may graze a wall; the tool's reach for
        /// the tool, which may not touch one), dearer nearer than its reach, and dearer where
        /// it comes within `clearance` of a `costly` body.
        Field field(const Workspace &ws, const std::vector<RouteObstacle> &obstacles, const Costly &costly,
                    Vec2 target, double tolerance, double closed, double clearance, double reach) const;
        Vec2 wayIn(const Field &f, Vec2 p) const;
        /// The cell whose centre is nearest `p`, clamped to the grid.
        std::size_t cellOf(Vec2 p) const;
        Vec2 centreOf(std::size_t cell) const;

        Vec2 origin_;        ///< the workspace's lower corner
        double cell_ = 0.0;  ///< cell width, m
        std::size_t columns_ = 0, rows_ = 0;
        std::vector<Field> fields_;
        Field tool_;
        bool hasTool_ = false;
        std::vector<Field> approach_;  ///< per goal.place entry, with objects to place and no tool goal
    };
}  // namespace kpmp
