// Checks a complete scene before any value reaches Box2D or OMPL.
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        std::string idx(const char *array, std::size_t i)
        {
            return std::string(array) + "[" + std::to_string(i) + "]";
        }

        /// Box2D asserts (and aborts the host) on degenerate polygons: reject
        /// anything that is not strictly convex with well separated vertices.
        void checkPolygon(const std::vector<Vec2> &v, const std::string &path)
        {
            const std::size_t n = v.size();
            if (n < 3 || n > static_cast<std::size_t>(limits::kMaxPolygonVertices))
                throw sceneError(path, "a polygon needs 3 to 8 vertices, found " + std::to_string(n));
            double area2 = 0.0;
            for (std::size_t i = 0; i < n; ++i)
                area2 += cross(v[i], v[(i + 1) % n]);
            if (area2 <= 2.0 * limits::kMinSize * limits::kMinSize)
                throw sceneError(path, "polygon is degenerate or not counter-clockwise (area " +
                                           std::to_string(0.5 * area2) + " m^2)");
            for (std::size_t i = 0; i < n; ++i)
            {
                const Vec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
                if (length(b - a) < 0.5 * limits::kMinSize)
                    throw sceneError(path + "[" + std::to_string((i + 1) % n) + "]",
                                     "vertex closer than 0.01 m to the previous one");
                // Strictly left turns only: a straight or reflex corner is not convex.
                const double turn = cross(b - a, c - b) / (length(b - a) * length(c - b) + 1e-300);
                if (turn <= 1e-3)
                    throw sceneError(path + "[" + std::to_string((i + 1) % n) + "]",
                                     "polygon is not strictly convex at this vertex");
            }
        }

        void checkShape(const Shape &s, const std::string &path)
        {
            switch (s.type)
            {
                case ShapeType::Box:
                    requireInRange(s.width, limits::kMinSize, limits::kMaxSize, path + ".width");
                    requireInRange(s.depth, limits::kMinSize, limits::kMaxSize, path + ".depth");
                    break;
                case ShapeType::Circle:
                    requireInRange(s.radius, 0.5 * limits::kMinSize, 0.5 * limits::kMaxSize, path + ".radius");
                    break;
                case ShapeType::Polygon:
                    checkPolygon(s.vertices, path + ".vertices");
                    if (s.boundingRadius() > limits::kMaxSize)
                        throw sceneError(path + ".vertices", "polygon larger than 50 m");
                    break;
            }
        }

        void checkInside(const Workspace &ws, Vec2 p, const std::string &path)
        {
            if (!ws.contains(p))
                throw sceneError(path, "lies outside the workspace");
        }

    }  // namespace

    void requireInRange(double v, double lo, double hi, const std::string &path)
    {
        if (isUnset(v))
            throw sceneError(path, "missing (neither the scene nor its ontology gives it)");
        if (!(v >= lo && v <= hi))
            throw sceneError(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                                       std::to_string(v));
    }

    void validateScene(const Scene &s)
    {
        const Workspace &ws = s.workspace;
        if (!(ws.min.x < ws.max.x) || !(ws.min.y < ws.max.y))
            throw sceneError("workspace", "min must be below max on both axes");
        if (ws.max.x - ws.min.x > limits::kMaxWorkspace || ws.max.y - ws.min.y > limits::kMaxWorkspace ||
            std::fabs(ws.min.x) > 1e4 || std::fabs(ws.min.y) > 1e4)
            throw sceneError("workspace", "larger than 500 m or far from the origin");

        for (std::size_t i = 0; i < s.fixed.size(); ++i)
        {
            checkShape(s.fixed[i].shape, idx("fixed", i) + ".shape");
            checkInside(ws, {s.fixed[i].pose.x, s.fixed[i].pose.y}, idx("fixed", i) + ".pose");
        }
        for (std::size_t i = 0; i < s.movable.size(); ++i)
        {
            const MovableObject &m = s.movable[i];
            const std::string p = idx("movable", i);
            checkShape(m.shape, p + ".shape");
            checkInside(ws, {m.pose.x, m.pose.y}, p + ".pose");
            requireInRange(std::hypot(m.velocity.vx, m.velocity.vy), 0.0, s.physics.maxLinearSpeed, p + ".velocity");
            requireInRange(m.velocity.w, -s.physics.maxAngularSpeed, s.physics.maxAngularSpeed, p + ".velocity[2]");
            requireInRange(m.mass, 1e-3, limits::kMaxMass, p + ".mass");
            requireInRange(m.groundFriction, 0.0, limits::kMaxFriction, p + ".ground_friction");
            if (m.declared == DeclaredClass::Unset)
                throw sceneError(p + ".class", "missing (neither the scene nor its ontology classifies the object)");
            if (m.declared == DeclaredClass::Constrained && m.axis == MotionAxis::None)
                throw sceneError(p + ".axis", "a constrained object needs a motion axis (\"x\" or \"y\")");
            if (m.declared == DeclaredClass::Constrained && m.shape.type == ShapeType::Circle)
                throw sceneError(p + ".shape", "a constrained object must be a box or polygon");
        }

        // The parser's ranges again: a goal set through the API reaches here without it.
        if (!s.goal.forTool && s.goal.place.empty())
            throw sceneError("goal", "needs a position for the tool, objects to place, or both");
        if (s.goal.forTool)
        {
            requireInRange(s.goal.tolerance, 1e-3, limits::kMaxWorkspace, "goal.tolerance");
            if (!isUnset(s.goal.heading))
                requireInRange(s.goal.heading, -M_PI, M_PI, "goal.heading");
            requireInRange(s.goal.headingTolerance, 1e-3, M_PI, "goal.heading_tolerance");
            if (!std::isfinite(s.goal.position.x) || !std::isfinite(s.goal.position.y))
                throw sceneError("goal.position", "not a finite number");
        }
        if (!s.goal.forTool)
            ;  // only objects to place
        else if (s.goal.objectIndex < 0)
            checkInside(ws, s.goal.position, "goal.position");
        else if (length(s.goal.position) > limits::kMaxSize)
            throw sceneError("goal.position", "more than 50 m from its object");
        for (std::size_t k = 0; k < s.goal.place.size(); ++k)
        {
            const PlaceGoal &p = s.goal.place[k];
            const std::string path = "goal.place[" + std::to_string(k) + "]";
            if (p.objectIndex < 0 || p.objectIndex >= static_cast<int>(s.movable.size()))
                throw sceneError(path + ".object", "\"" + p.object + "\" is not a movable object in the world");
            if (p.objectIndex == s.goal.objectIndex && s.goal.forTool)
                throw sceneError(path + ".object", "\"" + p.object +
                                                       "\" carries the tool's grasp goal (goal.object): it cannot be pushed into a place too");
            requireInRange(p.tolerance, 1e-3, limits::kMaxWorkspace, path + ".tolerance");
            if (!isUnset(p.heading))
                requireInRange(p.heading, -M_PI, M_PI, path + ".heading");
            requireInRange(p.headingTolerance, 1e-3, M_PI, path + ".heading_tolerance");
            if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y))
                throw sceneError(path + ".position", "not a finite number");
            checkInside(ws, p.position, path + ".position");
        }
        if (!isUnset(s.reasoning.regionDepth))
            requireInRange(s.reasoning.regionDepth, limits::kMinSize, limits::kMaxSize, "reasoning.region_depth");
        // Directed and target-aimed controls must leave uniform ones, or a planner is no
        // longer probabilistically complete (planning/target_aimed_sampler.hpp).
        const double uniform = s.reasoning.uniformShare();
        if (uniform < kMinUniformShare - 1e-12)
            throw sceneError("reasoning.target_share",
                             "with steer_share " + std::to_string(s.reasoning.steerShare) + " it leaves " +
                                 std::to_string(uniform) + " of the controls uniform; at least " +
                                 std::to_string(kMinUniformShare) + " must be ((1 - steer_share) (1 - target_share))");
    }
}  // namespace kpmp
