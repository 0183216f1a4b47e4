#include "run_fields.hpp"

namespace cli::bench
{
    const std::vector<RunField> &runFields()
    {
        // OMPL's own names where it has one ("time", "graph states", "approximate solution").
        static const std::vector<RunField> fields = {
            {"solved", "solved BOOLEAN", &kpmp_metrics::solved},
            {"exact", "exact BOOLEAN", &kpmp_metrics::exact},
            {"approximate", "approximate solution BOOLEAN", &kpmp_metrics::approximate},
            {"goal_distance", "goal distance REAL", &kpmp_metrics::goal_distance},
            {"planning_time_s", "time REAL", &kpmp_metrics::planning_time_s},
            {"power", "power REAL", &kpmp_metrics::power},
            {"energy_j", "energy REAL", &kpmp_metrics::energy_j},
            {"mean_power_w", "mean power REAL", &kpmp_metrics::mean_power_w},
            {"peak_step_power_w", "peak step power REAL", &kpmp_metrics::peak_step_power_w},
            {"path_duration_s", "path duration REAL", &kpmp_metrics::path_duration_s},
            {"path_steps", "path steps INTEGER", &kpmp_metrics::path_steps},
            {"object_travel_m", "object travel REAL", &kpmp_metrics::object_travel_m},
            {"peak_object_speed_m_s", "peak object speed REAL", &kpmp_metrics::peak_object_speed_m_s},
            {"contact_time_s", "contact time REAL", &kpmp_metrics::contact_time_s},
            {"replay_ok", "replay ok BOOLEAN", &kpmp_metrics::replay_ok},
            {"replay_max_error", "replay max error REAL", &kpmp_metrics::replay_max_error},
            {"tree_states", "graph states INTEGER", &kpmp_metrics::tree_states},
            {"propagations", "propagations INTEGER", &kpmp_metrics::propagations},
            {"propagations_move", "propagations move INTEGER", &kpmp_metrics::propagations_move},
            {"propagations_interaction", "propagations interaction INTEGER", &kpmp_metrics::propagations_interaction},
            {"propagations_contact", "propagations contact INTEGER", &kpmp_metrics::propagations_contact},
            {"power_before", "power before REAL", &kpmp_metrics::power_before},
            {"path_duration_before_s", "path duration before REAL", &kpmp_metrics::path_duration_before_s},
            {"path_steps_before", "path steps before INTEGER", &kpmp_metrics::path_steps_before},
            {"shortcut_time_s", "shortcut time REAL", &kpmp_metrics::shortcut_time_s},
            {"shortcut_edits", "shortcut edits INTEGER", &kpmp_metrics::shortcut_edits},
            {"energy_before_j", "energy before REAL", &kpmp_metrics::energy_before_j},
            {"mean_power_before_w", "mean power before REAL", &kpmp_metrics::mean_power_before_w},
            {"peak_step_power_before_w", "peak step power before REAL", &kpmp_metrics::peak_step_power_before_w},
            {"object_travel_before_m", "object travel before REAL", &kpmp_metrics::object_travel_before_m},
            {"peak_object_speed_before_m_s", "peak object speed before REAL", &kpmp_metrics::peak_object_speed_before_m_s},
            {"contact_time_before_s", "contact time before REAL", &kpmp_metrics::contact_time_before_s},
            {"objects_to_place", "objects to place INTEGER", &kpmp_metrics::objects_to_place},
            {"objects_placed", "objects placed INTEGER", &kpmp_metrics::objects_placed},
            {"place_error_max_m", "place error max REAL", &kpmp_metrics::place_error_max_m},
            // --robustness: the solved plan in fresh drawn worlds (kpmp_robustness; 0 samples: not asked).
            {"robust_samples", "robustness worlds INTEGER", &kpmp_robustness::samples},
            {"robust_succeeded", "robustness succeeded INTEGER", &kpmp_robustness::succeeded},
            {"robust_reached_goal", "robustness reached goal INTEGER", &kpmp_robustness::reached_goal},
            {"robust_broke_rule", "robustness broke rule INTEGER", &kpmp_robustness::broke_rule},
            {"robust_success_share", "robustness success share REAL", &kpmp_robustness::success_share},
            {"robust_success_low", "robustness success low REAL", &kpmp_robustness::success_low},
            {"robust_success_high", "robustness success high REAL", &kpmp_robustness::success_high},
        };
        return fields;
    }
}  // namespace cli::bench
