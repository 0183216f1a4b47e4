#include "scene/scene_parser.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scene/json_reader.hpp"
#include "scene/reasoning_fields.hpp"
#include "scene/uncertainty_json.hpp"

namespace kpmp
{
    namespace
    {
        using limits::kMaxSize;
        using limits::kMinSize;

        Shape readShape(const JsonReader &r, bool sizesMayComeFromOntology)
        {
            Shape s;
            const std::string type = r.choice("type", {"box", "circle", "polygon"}, "");
            if (type == "box")
            {
                r.allowOnly({"type", "width", "depth"});
                s.type = ShapeType::Box;
                if (!sizesMayComeFromOntology || r.has("width"))
                    s.width = r.number("width", kMinSize, kMaxSize);
                if (!sizesMayComeFromOntology || r.has("depth"))
                    s.depth = r.number("depth", kMinSize, kMaxSize);
            }
            else if (type == "circle")
            {
                r.allowOnly({"type", "radius"});
                s.type = ShapeType::Circle;
                if (!sizesMayComeFromOntology || r.has("radius"))
                    s.radius = r.number("radius", 0.5 * kMinSize, 0.5 * kMaxSize);
            }
            else
            {
                r.allowOnly({"type", "vertices"});
                s.type = ShapeType::Polygon;
                const std::size_t n = r.arraySize("vertices", 3, limits::kMaxPolygonVertices);
                const JsonReader vs = r.array("vertices");
                for (std::size_t i = 0; i < n; ++i)
                {
                    const JsonReader v = vs.element(i);
                    if (!v.node().is_array() || v.node().size() != 2 || !v.node()[0].is_number() ||
                        !v.node()[1].is_number())
                        throw sceneError(v.path(), "expected [x, y]");
                    const double x = v.node()[0].get<double>(), y = v.node()[1].get<double>();
                    if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > kMaxSize || std::fabs(y) > kMaxSize)
                        throw sceneError(v.path(), "coordinates must be finite and within +-" +
                                                       std::to_string(static_cast<int>(kMaxSize)) + " m");
                    s.vertices.push_back({x, y});
                }
                // Accept either winding; Box2D and the region geometry want counter-clockwise.
                if (s.area() < 0.0)
                    std::reverse(s.vertices.begin(), s.vertices.end());
            }
            return s;
        }

        DeclaredClass readClass(const JsonReader &r)
        {
            if (!r.has("class"))
                return DeclaredClass::Unset;
            const std::string c = r.choice("class", {"fixed", "free", "constrained"}, "");
            return c == "fixed" ? DeclaredClass::Fixed : c == "free" ? DeclaredClass::Free : DeclaredClass::Constrained;
        }

        MotionAxis readAxis(const JsonReader &r)
        {
            if (!r.has("axis"))
                return MotionAxis::None;
            const std::string a = r.choice("axis", {"none", "x", "y"}, "");
            return a == "x" ? MotionAxis::X : a == "y" ? MotionAxis::Y : MotionAxis::None;
        }

        double optionalNumber(const JsonReader &r, const char *key, double lo, double hi)
        {
            return r.has(key) ? r.number(key, lo, hi) : kUnset;
        }

        void readPhysics(const JsonReader &r, Physics &p)
        {
            r.allowOnly({"time_step", "velocity_iterations", "position_iterations", "steps_per_propagation",
                         "gravity", "contact_tolerance", "max_linear_speed", "max_angular_speed", "culling"});
            p.timeStep = r.number("time_step", 1e-4, 0.1, p.timeStep);
            p.velocityIterations = static_cast<int>(r.integer("velocity_iterations", 1, 100, p.velocityIterations));
            p.positionIterations = static_cast<int>(r.integer("position_iterations", 1, 100, p.positionIterations));
            p.stepsPerPropagation =
                static_cast<int>(r.integer("steps_per_propagation", 1, 1000, p.stepsPerPropagation));
            p.gravity = r.number("gravity", 0.01, 100.0, p.gravity);
            p.contactTolerance = r.number("contact_tolerance", 1e-4, 0.5, p.contactTolerance);
            p.maxLinearSpeed = r.number("max_linear_speed", 0.01, 100.0, p.maxLinearSpeed);
            p.maxAngularSpeed = r.number("max_angular_speed", 0.01, 1000.0, p.maxAngularSpeed);
            p.culling = r.choice("culling", {"on", "off"}, "on") == "on";
        }

        void readPlanner(const JsonReader &r, PlannerDefaults &p)
        {
            if (!r.node().is_object())
                r.allowOnly({});  // says "expected an object"
            // Any other member is a planner parameter: numbers here, checked
            // against the planner table when the scene is loaded.
            static const std::set<std::string> common{"name", "mode", "seed", "time_limit", "min_control_steps",
                                                      "max_control_steps", "narrow_margin"};
            for (auto it = r.node().begin(); it != r.node().end(); ++it)
                if (!common.count(it.key()))
                    p.parameters[it.key()] = r.number(it.key().c_str());
            p.planner = r.string("name", p.planner);
            const std::string mode = r.choice("mode", {"kappa", "plain", "plain-narrow", "kappa-first"}, "kappa");
            p.mode = mode == "plain"          ? KPMP_MODE_PLAIN
                     : mode == "plain-narrow" ? KPMP_MODE_PLAIN_NARROW
                     : mode == "kappa-first"  ? KPMP_MODE_KAPPA_FIRST
                                              : KPMP_MODE_KAPPA;
            p.narrowMargin = r.number("narrow_margin", 0.0, 10.0, p.narrowMargin);
            p.seed = static_cast<std::uint32_t>(r.integer("seed", 1, 4294967295LL, p.seed));
            p.timeLimit = r.number("time_limit", 1e-3, limits::kMaxTimeLimit, p.timeLimit);
            p.minControlSteps = static_cast<int>(r.integer("min_control_steps", 1, limits::kMaxControlSteps, p.minControlSteps));
            p.maxControlSteps = static_cast<int>(r.integer("max_control_steps", 1, limits::kMaxControlSteps, p.maxControlSteps));
            if (p.minControlSteps > p.maxControlSteps)
                throw sceneError(r.childPath("min_control_steps"), "greater than max_control_steps");
        }

        std::string resolvePath(const std::string &baseDir, const std::string &path)
        {
            if (path.empty() || path[0] == '/' || baseDir.empty())
                return path;
            return baseDir + "/" + path;
        }
    }  // namespace

    Scene parseScene(const std::string &text, const std::string &baseDir, RobotReader readRobot)
    {
        nlohmann::json doc;
        try
        {
            doc = nlohmann::json::parse(text);
        }
        catch (const nlohmann::json::exception &e)  // parse_error, and out_of_range for 1e400
        {
            // e.what() says where: "parse error at line L, column C: ..."
            std::string what = e.what();
            const std::string tag = "] ";
            const std::size_t at = what.find(tag);
            throw Error(KPMP_E_PARSE, "scene is not valid JSON: " + (at == std::string::npos ? what : what.substr(at + 2)));
        }

        const JsonReader root(doc, "");
        root.allowOnly({"format", "version", "name", "ontology", "workspace", "physics", "robot", "fixed", "movable",
                        "goal", "planner", "reasoning", "uncertainty"});
        if (root.string("format") != "kpmp-scene")
            throw sceneError("format", "expected \"kpmp-scene\"");
        Scene scene;
        scene.version = static_cast<int>(root.integer("version", 1, 1000));
        if (scene.version != 1)
            throw sceneError("version", "this library reads format version 1, found " + std::to_string(scene.version));
        scene.name = root.string("name");
        if (root.has("ontology"))
            scene.ontologyPath = resolvePath(baseDir, root.string("ontology"));

        const JsonReader ws = root.object("workspace");
        ws.allowOnly({"min", "max"});
        scene.workspace.min = ws.vec2("min");
        scene.workspace.max = ws.vec2("max");

        if (root.has("physics"))
            readPhysics(root.object("physics"), scene.physics);
        readRobot(root.object("robot"), scene.robot);

        // One namespace for every body name: the ontology refers to bodies by it.
        std::set<std::string> names{scene.robot.name};
        const auto claimName = [&names](const JsonReader &r) {
            std::string n = r.string("name");
            if (n.empty())
                throw sceneError(r.childPath("name"), "must not be empty");
            if (!names.insert(n).second)
                throw sceneError(r.childPath("name"), "\"" + n + "\" is used by another body");
            return n;
        };

        if (root.has("fixed"))
        {
            const std::size_t n = root.arraySize("fixed", 0, limits::kMaxFixed);
            const JsonReader arr = root.array("fixed");
            for (std::size_t i = 0; i < n; ++i)
            {
                const JsonReader o = arr.element(i);
                o.allowOnly({"name", "shape", "pose"});
                FixedObject f;
                f.name = claimName(o);
                f.shape = readShape(o.object("shape"), false);
                f.pose = o.pose("pose");
                scene.fixed.push_back(std::move(f));
            }
        }
        if (root.has("movable"))
        {
            const std::size_t n = root.arraySize("movable", 0, limits::kMaxMovable);
            const JsonReader arr = root.array("movable");
            for (std::size_t i = 0; i < n; ++i)
            {
                const JsonReader o = arr.element(i);
                o.allowOnly({"name", "shape", "pose", "velocity", "mass", "ground_friction", "surface_friction", "class",
                             "axis", "uncertainty"});
                MovableObject m;
                m.name = claimName(o);
                m.shape = readShape(o.object("shape"), true);
                m.pose = o.pose("pose");
                m.velocity = o.velocity("velocity", true);
                m.mass = optionalNumber(o, "mass", 1e-3, limits::kMaxMass);
                m.groundFriction = optionalNumber(o, "ground_friction", 0.0, limits::kMaxFriction);
                m.surfaceFriction = o.number("surface_friction", 0.0, limits::kMaxFriction, m.surfaceFriction);
                m.declared = readClass(o);
                m.axis = readAxis(o);
                if (o.has("uncertainty"))
                    m.uncertainty = readBodyUncertainty(o.object("uncertainty"));
                scene.movable.push_back(std::move(m));
            }
        }

        if (root.has("uncertainty"))
            applyUncertaintyBlock(root.object("uncertainty"), scene, false);

        const JsonReader goal = root.object("goal");
        goal.allowOnly({"position", "tolerance", "heading", "heading_tolerance", "object", "place"});
        if (goal.has("place"))
        {
            const std::size_t n = goal.arraySize("place", 1, limits::kMaxMovable);
            const JsonReader list = goal.array("place");
            for (std::size_t k = 0; k < n; ++k)
            {
                const JsonReader g = list.element(k);
                g.allowOnly({"object", "position", "tolerance", "heading", "heading_tolerance"});
                PlaceGoal p;
                p.object = g.string("object");
                for (std::size_t i = 0; i < scene.movable.size(); ++i)
                    if (scene.movable[i].name == p.object)
                        p.objectIndex = static_cast<int>(i);
                if (p.objectIndex < 0)
                    throw sceneError(g.childPath("object"), "\"" + p.object + "\" is not a movable object of the scene");
                for (const PlaceGoal &q : scene.goal.place)
                    if (q.objectIndex == p.objectIndex)
                        throw sceneError(g.childPath("object"), "\"" + p.object + "\" has a place goal already");
                p.position = g.vec2("position");
                p.tolerance = g.number("tolerance", 1e-3, limits::kMaxWorkspace);
                if (g.has("heading"))
                    p.heading = g.number("heading", -M_PI, M_PI);
                p.headingTolerance = g.number("heading_tolerance", 1e-3, M_PI, p.headingTolerance);
                scene.goal.place.push_back(p);
            }
        }
        // With objects to place, the tool's goal is optional.
        scene.goal.forTool = scene.goal.place.empty() || goal.has("position");
        if (!scene.goal.forTool)
            for (const char *key : {"tolerance", "heading", "heading_tolerance", "object"})
                if (goal.has(key))
                    throw sceneError(goal.childPath(key), "a goal for the tool needs goal.position");
        if (goal.has("object"))
        {
            scene.goal.object = goal.string("object");
            for (std::size_t i = 0; i < scene.movable.size(); ++i)
                if (scene.movable[i].name == scene.goal.object)
                    scene.goal.objectIndex = static_cast<int>(i);
            if (scene.goal.objectIndex < 0)
                throw sceneError("goal.object", "\"" + scene.goal.object + "\" is not a movable object of the scene");
        }
        if (scene.goal.forTool)
        {
            scene.goal.position = goal.vec2("position");
            scene.goal.tolerance = goal.number("tolerance", 1e-3, limits::kMaxWorkspace);
        }
        else
            scene.goal.tolerance = 1.0;  // unused: no tool goal (kept in range for the checks that read it)
        if (goal.has("heading"))
            scene.goal.heading = goal.number("heading", -M_PI, M_PI);
        scene.goal.headingTolerance = goal.number("heading_tolerance", 1e-3, M_PI, scene.goal.headingTolerance);

        if (root.has("planner"))
            readPlanner(root.object("planner"), scene.planner);
        if (root.has("reasoning"))
        {
            const JsonReader r = root.object("reasoning");
            std::vector<const char *> keys{ReasoningRuleField::key};
            for (const ReasoningField &f : reasoningFields())
                keys.push_back(f.key);
            r.allowOnly(keys);
            // What the scene gives is recorded: the ontology may give the rest, never a different value.
            for (const ReasoningField &f : reasoningFields())
                if (r.has(f.key))
                {
                    f.set(scene.reasoning, f.integer() ? static_cast<double>(r.integer(f.key, static_cast<std::int64_t>(f.min),
                                                                                        static_cast<std::int64_t>(f.max)))
                                                       : r.number(f.key, f.min, f.max));
                    scene.reasoningGiven.insert(f.key);
                }
            if (r.has(ReasoningRuleField::key))
            {
                scene.reasoning.chainPushes =
                    ReasoningRuleField::chainPushes(r.choice(ReasoningRuleField::key, {"chain", "paper"}, "chain"));
                scene.reasoningGiven.insert(ReasoningRuleField::key);
            }
        }
        return scene;
    }
}  // namespace kpmp
