// K_M as a JSON document (for `kpmp knowledge` and the C ABI), with the
// instantiated knowledge kappa that the reasoning gives in one state.
#include <nlohmann/json.hpp>

#include "core/names.hpp"
#include "knowledge/reasoner.hpp"
#include "report/reports.hpp"
#include "robot/robot_kind.hpp"
#include "scene/reasoning_fields.hpp"

namespace kpmp
{
    std::string knowledgeToJson(const LoadedScene &ls)
    {
        const ManipulationKnowledge &km = ls.knowledge;
        const Scene &scene = ls.scene;
        const Reasoner &reasoner = *ls.reasoner;
        const WorldState at = startWorldState(scene, ls.geometry->robot());
        using nlohmann::json;
        json objects = json::array();
        for (const ObjectKnowledge &o : km.objects)
        {
            json regions = json::array();
            for (std::size_t i = 0; i < o.regions.size(); ++i)
            {
                const MRegion &r = o.regions[i];
                json poly = json::array();
                for (const Vec2 &v : r.polygon)
                    poly.push_back({v.x, v.y});
                regions.push_back({{"index", i},
                                   {"face", r.face},
                                   {"normal", {r.normal.x, r.normal.y}},
                                   {"opposite", r.opposite},
                                   {"polygon", poly}});
            }
            objects.push_back({{"name", o.name},
                               {"classification", objectClassName(o.objectClass)},
                               {"axis", o.axis == MotionAxis::X ? "x" : o.axis == MotionAxis::Y ? "y" : "none"},
                               {"properties",
                                {{"mass", o.mass},
                                 {"friction", o.groundFriction},
                                 {"push_force", o.pushForce},
                                 {"width", o.width},
                                 {"depth", o.depth}}},
                               {"regions", regions}});
        }
        // kappa in the given state: which mRegions are active, and what each object is now.
        json kappaObjects = json::array();
        for (std::size_t i = 0; i < km.objects.size(); ++i)
        {
            const RegionActivity a = reasoner.regions(at, i);
            json active = json::array();
            for (char flag : a.active)
                active.push_back(flag != 0);
            const bool manipulatable = km.objects[i].manipulatable();
            kappaObjects.push_back({{"name", km.objects[i].name},
                                    {"class_now", !manipulatable ? objectClassName(km.objects[i].objectClass)
                                                  : a.constrained ? "constrained" : "free"},
                                    {"regions_active", active}});
        }
        const Kappa k = reasoner.reason(at);
        const char *where = locationName(k.location);
        json fixed = json::array();
        for (const FixedObject &f : scene.fixed)
            fixed.push_back(f.name);
        const RobotKnowledge &r = km.robot;
        // Every reasoning setting in effect, wherever it came from (scene,
        // ontology or default); alpha and region depth as resolved.
        json reasoning = json::object();
        for (const ReasoningField &f : reasoningFields())
        {
            if (f.integer())
                reasoning[f.key] = static_cast<int>(f.get(km.settings));
            else
                reasoning[f.key] = f.get(km.settings);
        }
        reasoning["alpha"] = km.alpha;
        reasoning["region_depth"] = km.regionDepth;
        reasoning[ReasoningRuleField::key] = km.settings.chainPushes ? "chain" : "paper";
        json kinematic = json::object();
        scene.robot.kind->describe(scene.robot, kinematic);
        json doc = {{"scene", scene.name},
                    {"ontology", km.ontology},
                    {"robot",
                     {{"name", scene.robot.name},
                      {"dynamic", {{"force_range", {r.forceMin, r.forceMax}}, {"max_force", r.maxForce}, {"max_speed", r.maxSpeed}}},
                      {"type", scene.robot.kind->name},
                      {"mass", r.mass},
                      {"tool_radius", r.radius},
                      {"kinematic", kinematic}}},
                    {"reasoning", reasoning},
                    {"objects", objects},
                    {"fixed", fixed},
                    {"warnings", ls.warnings},
                    {"kappa_at_start",
                     {{"robot_location", where},
                      {"control_range", {k.range.min, k.range.max}},
                      {"objects", kappaObjects}}}};
        return doc.dump(2);
    }
}  // namespace kpmp
