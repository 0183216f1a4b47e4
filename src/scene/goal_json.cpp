#include "scene/goal_json.hpp"

#include <nlohmann/json.hpp>

namespace kpmp
{
    nlohmann::json goalJson(const Goal &goal)
    {
        nlohmann::json out = nlohmann::json::object();
        if (goal.forTool)
        {
            out = {{"position", {goal.position.x, goal.position.y}},
                   {"tolerance", goal.tolerance},
                   {"heading_tolerance", goal.headingTolerance}};
            if (goal.objectIndex >= 0)
                out["object"] = goal.object;
            if (!isUnset(goal.heading))
                out["heading"] = goal.heading;
        }
        for (const PlaceGoal &p : goal.place)
        {
            nlohmann::json g = {{"object", p.object},
                                {"position", {p.position.x, p.position.y}},
                                {"tolerance", p.tolerance},
                                {"heading_tolerance", p.headingTolerance}};
            if (!isUnset(p.heading))
                g["heading"] = p.heading;
            out["place"].push_back(std::move(g));
        }
        return out;
    }
}  // namespace kpmp
