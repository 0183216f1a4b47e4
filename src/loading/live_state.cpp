#include "loading/live_state.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "planning/problem.hpp"
#include "planning/validity_checker.hpp"
#include "robot/robot_kind.hpp"
#include "scene/goal_json.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        const std::shared_ptr<const LoadedScene> &rootOf(const std::shared_ptr<const LoadedScene> &scene)
        {
            return scene->root ? scene->root : scene;
        }

        /// Every object out of the world, at its root start, then the robot and the objects `scene` has from `w`.
        LiveState fromWorld(const std::shared_ptr<const LoadedScene> &scene, const WorldState &w)
        {
            LiveState s;
            s.root = rootOf(scene);
            for (const MovableObject &m : s.root->scene.movable)
                s.objects.push_back({m.pose, m.velocity, false});
            const RobotModel &robot = scene->geometry->robot();
            const BodyState &tool = w.robot();
            s.robotPose = robot.posedByJoints() ? scene->scene.robot.start : tool.pose;
            if (!robot.posedByJoints())
                s.robotVelocity = {tool.vx, tool.vy, robot.rotates() ? tool.w : 0.0};
            robot.readJoints(w, s.joints, s.jointRates);
            for (std::size_t i = 0; i < w.objectCount(); ++i)
            {
                const BodyState &b = w.object(i);
                s.objects[scene->rootObjects[i]] = {b.pose, {b.vx, b.vy, b.w}, true};
            }
            return s;
        }

        /// Where the ontology gave a value, keyed by this scene's object indices.
        std::map<std::string, std::string> renumberSources(const std::map<std::string, std::string> &sources,
                                                           const std::vector<std::size_t> &rootObjects)
        {
            std::map<std::string, std::string> out;
            for (const auto &[path, source] : sources)
            {
                if (path.rfind("movable[", 0) != 0)
                {
                    out[path] = source;
                    continue;
                }
                const std::size_t close = path.find(']');
                const std::size_t index = std::stoul(path.substr(8, close - 8));
                for (std::size_t i = 0; i < rootObjects.size(); ++i)
                    if (rootObjects[i] == index)
                        out["movable[" + std::to_string(i) + path.substr(close)] = source;
            }
            return out;
        }
    }  // namespace

    std::string startRuleBroken(const LoadedScene &scene, kpmp_mode mode)
    {
        // kappa-first plans a start kappa refuses by its plain searches alone: plain's rules decide.
        const Problem problem(scene.scene, *scene.geometry, *scene.reasoner,
                              mode == KPMP_MODE_KAPPA_FIRST ? KPMP_MODE_PLAIN : mode, 1, 1, 1);
        WorldState start;
        problem.startState(start);
        const auto *checker = static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        return checker->whyInvalid(start);
    }

    void requireValidStart(const LoadedScene &scene)
    {
        const std::string plain = startRuleBroken(scene, KPMP_MODE_PLAIN);
        if (!plain.empty())
            throw Error(KPMP_E_SCENE, "robot.start: the start state is invalid in every mode: " + plain);
        const std::string kappa = startRuleBroken(scene, KPMP_MODE_KAPPA);
        if (!kappa.empty())
            throw Error(KPMP_E_SCENE, "robot.start: the start state is invalid in kappa mode: " + kappa +
                                          " (plain and plain-narrow modes accept it)");
    }

    void requireStateOf(const LoadedScene &scene, const LiveState &state, const char *field, const char *whose)
    {
        const LoadedScene &root = scene.root ? *scene.root : scene;
        if (state.root.get() != &root)
            throw Error(KPMP_E_INVALID_ARGUMENT, std::string(field) + ": it belongs to scene '" +
                                                     state.root->scene.name + "' (another load), not to " + whose +
                                                     " scene file ('" + root.scene.name + "')");
    }

    LiveState startState(const std::shared_ptr<const LoadedScene> &scene)
    {
        LiveState s = fromWorld(scene, startWorldState(scene->scene, scene->geometry->robot()));
        // The start as given: the robot's pose and velocity as the scene states them.
        if (!scene->geometry->robot().posedByJoints())
        {
            s.robotPose = scene->scene.robot.start;
            s.robotVelocity = scene->scene.robot.velocity;
        }
        s.joints = scene->scene.robot.joints;
        s.jointRates = scene->scene.robot.jointRates;
        return s;
    }

    LiveState stateOf(const std::shared_ptr<const LoadedScene> &scene, const WorldState &w)
    {
        return fromWorld(scene, w);
    }

    std::shared_ptr<const LoadedScene> deriveScene(const LiveState &state, const Goal &goal,
                                                   std::shared_ptr<const Routes> keepRoutes)
    {
        const LoadedScene &root = *state.root;
        auto derived = std::make_shared<LoadedScene>();
        derived->root = state.root;
        derived->document = root.document;
        Scene &s = derived->scene;
        s = root.scene;
        s.robot.start = state.robotPose;
        s.robot.velocity = state.robotVelocity;
        s.robot.joints = state.joints;
        s.robot.jointRates = state.jointRates;
        s.movable.clear();
        for (std::size_t i = 0; i < state.objects.size(); ++i)
        {
            if (!state.objects[i].present)
                continue;
            MovableObject m = root.scene.movable[i];
            m.pose = state.objects[i].pose;
            m.velocity = state.objects[i].velocity;
            s.movable.push_back(std::move(m));
            derived->rootObjects.push_back(i);
        }
        s.ontologySources = renumberSources(root.scene.ontologySources, derived->rootObjects);
        s.goal = goal;
        s.goal.objectIndex = -1;
        if (!goal.object.empty())
        {
            for (std::size_t i = 0; i < s.movable.size(); ++i)
                if (s.movable[i].name == goal.object)
                    s.goal.objectIndex = static_cast<int>(i);
            if (s.goal.objectIndex < 0)
                throw sceneError("goal.object", "\"" + goal.object + "\" is not a movable object in the world");
        }
        // The objects to place, among the objects now in the world.
        for (std::size_t k = 0; k < s.goal.place.size(); ++k)
        {
            PlaceGoal &p = s.goal.place[k];
            p.objectIndex = -1;
            for (std::size_t i = 0; i < s.movable.size(); ++i)
                if (s.movable[i].name == p.object)
                    p.objectIndex = static_cast<int>(i);
            if (p.objectIndex < 0)
                throw sceneError("goal.place[" + std::to_string(k) + "].object",
                                 "\"" + p.object + "\" is not a movable object in the world");
        }
        derived->keptRoutes = std::move(keepRoutes);
        finishLoad(*derived);
        return derived;
    }

    std::string sceneFileJson(const LoadedScene &scene)
    {
        if (!scene.root)
            return scene.document->dump(2);
        nlohmann::json doc = *scene.document;
        const Scene &s = scene.scene;
        if (!s.ontologyPath.empty())
            doc["ontology"] = std::filesystem::absolute(s.ontologyPath).lexically_normal().string();
        s.robot.kind->writeStart(s.robot, doc["robot"]);
        nlohmann::json movable = nlohmann::json::array();
        for (std::size_t i = 0; i < s.movable.size(); ++i)
        {
            nlohmann::json object = (*scene.document)["movable"][scene.rootObjects[i]];
            const Pose &p = scene.givenPoses[i];
            const Twist &v = s.movable[i].velocity;
            object["pose"] = {p.x, p.y, p.theta};
            object.erase("velocity");
            if (!v.atRest())
                object["velocity"] = {v.vx, v.vy, v.w};
            movable.push_back(std::move(object));
        }
        if (doc.contains("movable") || !movable.empty())
            doc["movable"] = std::move(movable);
        doc["goal"] = goalJson(s.goal);
        return doc.dump(2);
    }
}  // namespace kpmp
