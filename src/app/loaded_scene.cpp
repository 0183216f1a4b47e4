#include "app/loaded_scene.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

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
    }  // namespace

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
        checkScene(loaded->scene);
        loaded->geometry = std::make_unique<SceneGeometry>(loaded->scene);
        checkStartOverlaps(loaded->scene, *loaded->geometry);
        loaded->settled = settleStart(loaded->scene, *loaded->geometry);
        if (loaded->settled.object >= 0)
        {
            const std::size_t i = static_cast<std::size_t>(loaded->settled.object);
            char moved[32];
            std::snprintf(moved, sizeof moved, "%.2f mm", 1000.0 * loaded->settled.largestMove);
            loaded->warnings.push_back("movable[" + std::to_string(i) + "]: '" + loaded->scene.movable[i].name +
                                       "' lay inside a contact skin and moved " + moved +
                                       " to rest at load (the farthest of the objects that did)");
        }
        loaded->knowledge = inferManipulationKnowledge(loaded->scene, loaded->geometry->robotRadius());
        loaded->reasoner = std::make_unique<Reasoner>(loaded->scene, *loaded->geometry, loaded->knowledge);
        return loaded;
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
}  // namespace kpmp
