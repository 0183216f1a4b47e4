// The scene's geometry as JSON, for renderers and bindings: every body's
// outline in its own frame, where it starts, and the goal.
#include <cmath>

#include <nlohmann/json.hpp>

#include "report/reports.hpp"
#include "robot/robot_kind.hpp"
#include "scene/goal_json.hpp"

namespace kpmp
{
    namespace
    {
        using nlohmann::json;

        json outline(const b2Shape &s)
        {
            if (s.m_type == b2Shape::e_circle)
                return {{"circle", s.m_radius}};
            const auto &p = static_cast<const b2PolygonShape &>(s);
            json pts = json::array();
            for (int i = 0; i < p.m_count; ++i)
                pts.push_back({p.m_vertices[i].x, p.m_vertices[i].y});
            return {{"polygon", pts}};
        }

        json pose(const Pose &p)
        {
            return {p.x, p.y, p.theta};
        }
    }  // namespace

    std::string sceneGeometryJson(const LoadedScene &ls)
    {
        const Scene &s = ls.scene;
        const SceneGeometry &g = *ls.geometry;
        const RobotModel &robot = g.robot();
        const WorldState start = startWorldState(s, robot);
        json fixed = json::array(), movable = json::array(), bodies = json::array();
        for (std::size_t i = 0; i < s.fixed.size(); ++i)
            fixed.push_back({{"name", s.fixed[i].name}, {"shape", outline(g.fixedShape(i))}, {"pose", pose(s.fixed[i].pose)}});
        for (std::size_t i = 0; i < s.movable.size(); ++i)
            movable.push_back(
                {{"name", s.movable[i].name}, {"shape", outline(g.movableShape(i))}, {"pose", pose(s.movable[i].pose)}});
        for (std::size_t b = 0; b < robot.bodyCount(); ++b)
            bodies.push_back({{"shape", outline(robot.bodyShape(b))},
                              {"pose", pose(start.bodies[b].pose)},
                              {"tool", b == robot.toolBody()},
                              {"collides", robot.bodyCollides(b)}});
        const char *type = s.robot.kind->name;
        const json goal = goalJson(s.goal);
        json doc = {{"name", s.name},
                    {"workspace", {{"min", {s.workspace.min.x, s.workspace.min.y}}, {"max", {s.workspace.max.x, s.workspace.max.y}}}},
                    {"fixed", fixed},
                    {"movable", movable},
                    {"robot", {{"type", type}, {"name", s.robot.name}, {"bodies", bodies}}},
                    {"goal", goal}};
        s.robot.kind->describe(s.robot, doc["robot"]);  // an arm's base, for instance
        doc["physics"] = physicsJson(ls);
        return doc.dump(1);
    }
}  // namespace kpmp
