#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/names.hpp"
#include "report/reports.hpp"

namespace kpmp
{
    namespace
    {
        nlohmann::json poseJson(const Pose &p)
        {
            return {p.x, p.y, p.theta};
        }

        /// The path's figures (docs/metrics.md), by the names kpmp_metrics gives them: `tag`
        /// ("_before": the path as found, before shortcutting) goes before the unit, as there.
        void addFigures(nlohmann::json &doc, const PathFigures &f, const std::string &tag)
        {
            doc["power" + tag] = f.power;
            doc["energy" + tag + "_j"] = f.energy;
            doc["path_duration" + tag + "_s"] = f.duration;
            doc["path_steps" + tag] = f.steps;
            doc["mean_power" + tag + "_w"] = f.meanPower;
            doc["peak_step_power" + tag + "_w"] = f.peakStepPower;
            doc["object_travel" + tag + "_m"] = f.objectTravel;
            doc["peak_object_speed" + tag + "_m_s"] = f.peakObjectSpeed;
            doc["contact_time" + tag + "_s"] = f.contactTime;
        }
    }  // namespace

    std::string solutionToJson(const Solution &s, bool includePath, bool includeTree)
    {
        using nlohmann::json;
        json doc = {{"scene", s.scene},
                    {"planner", s.planner},
                    {"mode", modeName(s.mode)},
                    {"seed", s.seed},
                    {"solved", s.solved},
                    {"approximate", s.approximate},
                    {"shortcut_cost", shortcutCostName(s.shortcutCost)},
                    {"shortcut_edits", s.shortcutEdits},
                    {"shortcut_time_s", s.shortcutTime},
                    {"shortcut_steps_resimulated", s.shortcutSteps},
                    {"exact", s.exact},
                    {"goal_distance", s.goalDistance},
                    {"planning_time_s", s.planningTime},
                    {"path_controls", s.segments.size()},
                    {"replay_ok", s.replayOk},
                    {"path_check_ok", s.pathCheckOk},
                    {"replay_max_error", s.replayMaxError},
                    {"tree_states", s.treeStates},
                    {"tree_bytes", s.treeBytes},
                    {"propagations", s.propagations},
                    {"propagations_move", s.propagationsMove},
                    {"propagations_interaction", s.propagationsInteraction},
                    {"propagations_contact", s.propagationsContact}};
        // One vocabulary (docs/metrics.md, "Result fields"): kpmp_metrics' names, flat.
        addFigures(doc, s.figures, "");
        addFigures(doc, s.before, "_before");
        // kpmp_metrics' names: all 0 without objects to place.
        std::size_t placedCount = 0;
        double placeErrorMax = 0.0;
        for (const PlaceOutcome &p : s.placed)
        {
            placedCount += p.inPlace ? 1 : 0;
            placeErrorMax = std::max(placeErrorMax, p.error);
        }
        doc["objects_to_place"] = s.placed.size();
        doc["objects_placed"] = placedCount;
        doc["place_error_max_m"] = placeErrorMax;
        if (!s.placed.empty())
        {
            // Objects to place: how many rest in their places, and how far each ended from its own.
            json objects = json::array();
            std::size_t inPlace = 0;
            for (const PlaceOutcome &p : s.placed)
            {
                inPlace += p.inPlace ? 1 : 0;
                objects.push_back({{"object", s.objectNames[static_cast<std::size_t>(p.object)]},
                                   {"error_m", p.error},
                                   {"heading_error_rad", std::isnan(p.headingError) ? json(nullptr) : json(p.headingError)},
                                   {"speed_m_s", p.speed},
                                   {"in_place", p.inPlace}});
            }
            doc["placed"] = {{"in_place", inPlace}, {"of", s.placed.size()}, {"objects", objects}};
        }
        if (s.robustParticles > 0)
            doc["robust"] = {{"particles", s.robustParticles},
                             {"success_share", s.robustShare},
                             {"planned_share", s.robustPlannedShare},
                             {"unknown_states", s.robustUnknownStates}};
        if (includePath)
        {
            json controls = json::array();
            for (const Segment &g : s.segments)
                controls.push_back({{"control", g.control}, {"steps", g.steps}});
            json path = json::array();
            for (std::size_t i = 0; i < s.states.size(); ++i)
            {
                const WorldState &w = s.states[i];
                json objects = json::object();
                for (std::size_t o = 0; o < w.objectCount(); ++o)
                    objects[s.objectNames[o]] = poseJson(w.object(o).pose);
                json bodies = json::array();
                for (std::size_t b = 0; b < w.robotBodies; ++b)
                    bodies.push_back(poseJson(w.bodies[b].pose));
                json entry = {{"t", 0.0}, {"robot", poseJson(w.robot().pose)}, {"robot_bodies", bodies},
                              {"objects", objects}};
                if (i < s.steps.size())
                {
                    const StepRecord &r = s.steps[i];
                    entry["force"] = {r.actuation.force.x, r.actuation.force.y};
                    if (!r.actuation.torques.empty())
                        entry["torques"] = r.actuation.torques;
                    entry["location"] = locationName(r.kappa.location);
                    entry["range"] = {r.kappa.range.min, r.kappa.range.max};
                    entry["contact"] = r.kappa.contactObject >= 0 ? json(s.objectNames[r.kappa.contactObject]) : json();
                    entry["power"] = r.power;
                }
                path.push_back(entry);
            }
            double t = 0.0;
            for (std::size_t i = 0; i < path.size(); ++i)
            {
                path[i]["t"] = t;
                if (i < s.steps.size())
                    t += s.steps[i].duration;
            }
            doc["controls"] = controls;
            doc["path"] = path;
        }
        if (includeTree)
            doc["tree"] = s.treeEdges;
        return doc.dump(includePath || includeTree ? 1 : 2);
    }
}  // namespace kpmp
