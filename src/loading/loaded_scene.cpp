#include "loading/loaded_scene.hpp"

#include <algorithm>

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "knowledge/ontology_merge.hpp"
#include "planning/planner_table.hpp"
#include "robot/robot_kind.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        constexpr std::size_t kMaxSceneBytes = 16u << 20;

        /// Gap between the cores of two shapes (Box2D's skin left out), so
        /// bodies placed exactly flush are accepted and overlapping ones are not.
        double coreGap(const b2Shape &a, const Pose &pa, const b2Shape &b, const Pose &pb)
        {
            b2DistanceInput in;
            in.proxyA.Set(&a, 0);
            in.proxyB.Set(&b, 0);
            in.transformA = toB2Transform(pa);
            in.transformB = toB2Transform(pb);
            in.useRadii = a.m_type == b2Shape::e_circle || b.m_type == b2Shape::e_circle;
            if (in.useRadii)
            {
                // Count a circle's true radius but no polygon skin.
                in.proxyA.m_radius = a.m_type == b2Shape::e_circle ? a.m_radius : 0.0f;
                in.proxyB.m_radius = b.m_type == b2Shape::e_circle ? b.m_radius : 0.0f;
            }
            b2SimplexCache cache;
            cache.count = 0;
            b2DistanceOutput out;
            b2Distance(&out, &cache, &in);
            if (out.distance > 0.0f)
                return out.distance;
            // Zero also means "overlapping": tell the two apart by a test at a shrunk scale.
            return b2TestOverlap(&a, 0, &b, 0, in.transformA, in.transformB) ? -1.0 : 0.0;
        }

        void checkStartOverlaps(const Scene &s, const SceneGeometry &g)
        {
            const RobotModel &robot = g.robot();
            const WorldState start = startWorldState(s, robot);
            const char *where = s.robot.kind->bodiesField;
            for (std::size_t b = 0; b < robot.bodyCount(); ++b)
            {
                if (!robot.bodyCollides(b))
                    continue;
                const Pose &pose = start.bodies[b].pose;
                for (std::size_t f = 0; f < s.fixed.size(); ++f)
                    if (coreGap(robot.bodyShape(b), pose, g.fixedShape(f), s.fixed[f].pose) < 0.0)
                        throw sceneError(where, "the robot overlaps fixed object '" + s.fixed[f].name + "'");
                for (std::size_t i = 0; i < s.movable.size(); ++i)
                    if (coreGap(robot.bodyShape(b), pose, g.movableShape(i), s.movable[i].pose) < 0.0)
                        throw sceneError(where, "the robot overlaps '" + s.movable[i].name + "'");
            }
            for (std::size_t i = 0; i < s.movable.size(); ++i)
            {
                const std::string path = "movable[" + std::to_string(i) + "].pose";
                for (std::size_t f = 0; f < s.fixed.size(); ++f)
                    if (coreGap(g.movableShape(i), s.movable[i].pose, g.fixedShape(f), s.fixed[f].pose) < 0.0)
                        throw sceneError(path, "'" + s.movable[i].name + "' overlaps fixed object '" + s.fixed[f].name + "'");
                for (std::size_t j = 0; j < i; ++j)
                    if (coreGap(g.movableShape(i), s.movable[i].pose, g.movableShape(j), s.movable[j].pose) < 0.0)
                        throw sceneError(path, "'" + s.movable[i].name + "' overlaps '" + s.movable[j].name + "'");
            }
        }

        /// Where body `shape` at `pose` leaves the workspace (a vertex, or a circle's
        /// extreme point), if it does: the workspace bounds everything that moves, whole.
        std::optional<Vec2> reachesOutside(const Workspace &ws, const b2Shape &shape, const Pose &pose)
        {
            std::vector<Vec2> outline;
            if (shape.m_type == b2Shape::e_circle)
                for (const Vec2 d : {Vec2{1, 0}, Vec2{-1, 0}, Vec2{0, 1}, Vec2{0, -1}})
                    outline.push_back(toWorld(pose, static_cast<const b2CircleShape &>(shape).m_radius * d));
            else
            {
                const auto &poly = static_cast<const b2PolygonShape &>(shape);
                for (int v = 0; v < poly.m_count; ++v)
                    outline.push_back(toWorld(pose, {poly.m_vertices[v].x, poly.m_vertices[v].y}));
            }
            for (const Vec2 &p : outline)
                if (!ws.contains(p))
                    return p;
            return std::nullopt;
        }

        void checkWhollyInside(const Scene &s, const SceneGeometry &g)
        {
            const auto at = [](Vec2 p) { return " (at " + std::to_string(p.x) + ", " + std::to_string(p.y) + ")"; };
            for (std::size_t i = 0; i < s.movable.size(); ++i)
                if (const auto p = reachesOutside(s.workspace, g.movableShape(i), s.movable[i].pose))
                    throw sceneError("movable[" + std::to_string(i) + "].pose",
                                     "the body reaches outside the workspace" + at(*p));
            if (const auto p = robotReachesOutside(s, g, startWorldState(s, g.robot())))
                throw sceneError(s.robot.kind->bodiesField, "the robot reaches outside the workspace" + at(*p));
        }

        /// A goal the robot can never meet is refused before a search spends its time limit on it.
        void checkGoal(const Scene &s, const SceneGeometry &g, const ManipulationKnowledge &km)
        {
            const Goal &goal = s.goal;
            if (!isUnset(goal.heading) && !g.robot().rotates())
                throw sceneError("goal.heading", std::string("the ") + s.robot.kind->name +
                                                     " robot's tool keeps its heading: a heading goal can never be met");
            // A point no object, and no tool, can ever get to.
            const auto unreachable = [&](Vec2 p, const std::string &field) {
                const b2Vec2 at(static_cast<float>(p.x), static_cast<float>(p.y));
                for (std::size_t f = 0; f < s.fixed.size(); ++f)
                    if (g.fixedShape(f).TestPoint(toB2Transform(s.fixed[f].pose), at))
                        throw sceneError(field, "lies inside fixed object '" + s.fixed[f].name + "'");
                for (std::size_t i = 0; i < s.movable.size(); ++i)
                    if (!km.objects[i].manipulatable() && g.movableShape(i).TestPoint(toB2Transform(s.movable[i].pose), at))
                        throw sceneError(field, "lies inside '" + s.movable[i].name +
                                                    "', which is too heavy for the robot to push");
            };
            for (std::size_t k = 0; k < goal.place.size(); ++k)
            {
                const PlaceGoal &p = goal.place[k];
                const std::string path = "goal.place[" + std::to_string(k) + "]";
                const ObjectKnowledge &o = km.objects[static_cast<std::size_t>(p.objectIndex)];
                if (!o.manipulatable())
                    throw sceneError(path + ".object", "'" + p.object + "' is " +
                                                           (o.objectClass == KPMP_OBJECT_TOO_HEAVY
                                                                ? "too heavy for the robot to push"
                                                                : "fixed") +
                                                           ": it can never be placed");
                unreachable(p.position, path + ".position");
            }
            if (goal.forTool && goal.objectIndex < 0)  // a goal attached to an object moves with it
                unreachable(goal.position, "goal.position");
        }
    }  // namespace

    std::optional<Vec2> robotReachesOutside(const Scene &scene, const SceneGeometry &geometry, const WorldState &w)
    {
        const RobotModel &robot = geometry.robot();
        for (std::size_t b = 0; b < robot.bodyCount(); ++b)
            if (const auto p = reachesOutside(scene.workspace, robot.bodyShape(b), w.bodies[b].pose))
                return p;
        return std::nullopt;
    }

    Scene readScene(const std::string &json, const std::string &baseDir)
    {
        return parseScene(json, baseDir, readRobot);
    }

    void checkScene(const Scene &scene)
    {
        validateScene(scene);
        validateRobot(scene);
        const PlannerDefaults &p = scene.planner;
        if (!findPlanner(p.planner))
            throw sceneError("planner.name", "\"" + p.planner + "\" is not one of " + plannerNameList());
        for (const auto &[key, value] : p.parameters)
        {
            const PlannerParameter *param = findParameter(key);
            if (!param)
                throw sceneError("planner." + key, "unknown field");
            checkParameter(*param, value, "planner." + key, KPMP_E_SCENE);
        }
    }

    std::shared_ptr<const LoadedScene> loadScene(const std::string &json, const std::string &baseDir)
    {
        if (json.size() > kMaxSceneBytes)
            throw Error(KPMP_E_SCENE, "scene: larger than 16 MiB");
        auto loaded = std::make_shared<LoadedScene>();
        loaded->scene = readScene(json, baseDir);
        completeFromOntology(loaded->scene);
        // The parser accepted the text: it is JSON.
        loaded->document = std::make_shared<const nlohmann::json>(nlohmann::json::parse(json));
        for (std::size_t i = 0; i < loaded->scene.movable.size(); ++i)
            loaded->rootObjects.push_back(i);
        finishLoad(*loaded);
        return loaded;
    }

    void finishLoad(LoadedScene &loaded)
    {
        try
        {
            checkScene(loaded.scene);
        }
        catch (const Error &e)
        {
            // A value the ontology gave: say where it stands, not only the scene field it fills.
            const std::string message = e.what();
            for (const auto &[path, source] : loaded.scene.ontologySources)
                if (message.compare(0, path.size() + 2, path + ": ") == 0)
                    throw Error(e.status(), source + ": " + message.substr(path.size() + 2) + " (" + path + ")");
            throw;
        }
        loaded.geometry = std::make_unique<SceneGeometry>(loaded.scene);
        checkWhollyInside(loaded.scene, *loaded.geometry);
        checkStartOverlaps(loaded.scene, *loaded.geometry);
        loaded.givenPoses.clear();
        for (const MovableObject &m : loaded.scene.movable)
            loaded.givenPoses.push_back(m.pose);
        loaded.settled = settleStart(loaded.scene, *loaded.geometry);
        loaded.warnings.clear();
        if (loaded.settled.object >= 0)
        {
            const std::size_t i = static_cast<std::size_t>(loaded.settled.object);
            char moved[32];
            std::snprintf(moved, sizeof moved, "%.2f mm", 1000.0 * loaded.settled.largestMove);
            loaded.warnings.push_back("movable[" + std::to_string(i) + "]: '" + loaded.scene.movable[i].name +
                                      "' lay inside a contact skin and moved " + moved +
                                      " to rest at load (the farthest of the objects that did)");
        }
        loaded.knowledge = inferManipulationKnowledge(loaded.scene, loaded.geometry->robotRadius());
        checkGoal(loaded.scene, *loaded.geometry, loaded.knowledge);
        for (std::size_t i = 0; i < loaded.knowledge.objects.size(); ++i)
            if (loaded.knowledge.objects[i].manipulatable() && loaded.knowledge.objects[i].regions.empty())
                loaded.warnings.push_back("movable[" + std::to_string(i) + "]: '" + loaded.scene.movable[i].name +
                                          "' has no mRegion: in kappa mode the robot may push it from nowhere");
        loaded.reasoner = std::make_unique<Reasoner>(loaded.scene, *loaded.geometry, loaded.knowledge, loaded.keptRoutes);
    }

    std::shared_ptr<const LoadedScene> loadSceneFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Error(KPMP_E_IO, "cannot open scene file '" + path + "'");
        std::ostringstream text;
        text << in.rdbuf();
        if (in.bad())
            throw Error(KPMP_E_IO, "cannot read scene file '" + path + "'");
        const std::size_t slash = path.find_last_of('/');
        const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
        return loadScene(text.str(), dir);
    }

    std::size_t fileObjectCount(const LoadedScene &scene)
    {
        return scene.root ? scene.root->scene.movable.size() : scene.scene.movable.size();
    }

    int objectOfFile(const LoadedScene &scene, std::size_t fileIndex)
    {
        const auto at = std::lower_bound(scene.rootObjects.begin(), scene.rootObjects.end(), fileIndex);
        return at != scene.rootObjects.end() && *at == fileIndex ? static_cast<int>(at - scene.rootObjects.begin())
                                                                 : -1;
    }
}  // namespace kpmp
