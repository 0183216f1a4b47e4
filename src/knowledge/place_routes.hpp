#pragma once
// Where an object to place must travel: for every goal.place entry, the length of the
// shortest way its centre can take to its place around the bodies that do not move (fixed
// bodies, objects the knowledge classes as fixed, the workspace's edge), on a grid computed
// once per loaded scene. A straight line to a place behind a wall points into the wall; this
// way goes through the doorway. κ's steering pushes along it, KPIECE1's projection and OMPL's
// goal distance count progress by it (docs/architecture.md, "Objects to place").
#include <cstddef>
#include <vector>

#include "core/geometry.hpp"
#include "knowledge/manipulation_knowledge.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    class PlaceRoutes
    {
    public:
        PlaceRoutes(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km);

        /// How far the centre of goal.place[k]'s object, standing at `p`, must travel to its place, m.
        /// Where no way leads there on the grid: the straight distance.
        double distance(std::size_t k, Vec2 p) const;
        /// Which way to push goal.place[k]'s object from `p`: a unit vector towards a point a
        /// little way down its route (the place itself when it is that near).
        Vec2 way(std::size_t k, Vec2 p) const;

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
        /// The cell whose centre is nearest `p`, clamped to the grid.
        std::size_t cellOf(Vec2 p) const;
        Vec2 centreOf(std::size_t cell) const;

        Vec2 origin_;        ///< the workspace's lower corner
        double cell_ = 0.0;  ///< cell width, m
        std::size_t columns_ = 0, rows_ = 0;
        std::vector<Field> fields_;
    };
}  // namespace kpmp
