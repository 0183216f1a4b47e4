#include "run_fields.hpp"

namespace cli::bench
{
    const std::vector<RunField> &runFields()
    {
        // One vocabulary (docs/metrics.md, "Result fields"): the OMPL log's properties carry the
        // same names, but where OMPL has a name of its own ("time", "graph states", "approximate
        // solution"), which its Planner Arena reads.
        static const std::vector<RunField> fields = {
            {"solved", "solved BOOLEAN", &kpmp_metrics::solved},
            {"exact", "exact BOOLEAN", &kpmp_metrics::exact},
            {"approximate", "approximate solution BOOLEAN", &kpmp_metrics::approximate},
            {"goal_distance", "goal_distance REAL", &kpmp_metrics::goal_distance},
            {"planning_time_s", "time REAL", &kpmp_metrics::planning_time_s},
            {"power", "power REAL", &kpmp_metrics::power},
            {"energy_j", "energy_j REAL", &kpmp_metrics::energy_j},
            {"mean_power_w", "mean_power_w REAL", &kpmp_metrics::mean_power_w},
            {"peak_step_power_w", "peak_step_power_w REAL", &kpmp_metrics::peak_step_power_w},
            {"path_duration_s", "path_duration_s REAL", &kpmp_metrics::path_duration_s},
            {"path_steps", "path_steps INTEGER", &kpmp_metrics::path_steps},
            {"object_travel_m", "object_travel_m REAL", &kpmp_metrics::object_travel_m},
            {"peak_object_speed_m_s", "peak_object_speed_m_s REAL", &kpmp_metrics::peak_object_speed_m_s},
            {"contact_time_s", "contact_time_s REAL", &kpmp_metrics::contact_time_s},
            {"replay_ok", "replay_ok BOOLEAN", &kpmp_metrics::replay_ok},
            {"replay_max_error", "replay_max_error REAL", &kpmp_metrics::replay_max_error},
            {"tree_states", "graph states INTEGER", &kpmp_metrics::tree_states},
            {"tree_bytes", "tree_bytes INTEGER", &kpmp_metrics::tree_bytes},
            {"propagations", "propagations INTEGER", &kpmp_metrics::propagations},
            {"propagations_move", "propagations_move INTEGER", &kpmp_metrics::propagations_move},
            {"propagations_interaction", "propagations_interaction INTEGER", &kpmp_metrics::propagations_interaction},
            {"propagations_contact", "propagations_contact INTEGER", &kpmp_metrics::propagations_contact},
            {"power_before", "power_before REAL", &kpmp_metrics::power_before},
            {"path_duration_before_s", "path_duration_before_s REAL", &kpmp_metrics::path_duration_before_s},
            {"path_steps_before", "path_steps_before INTEGER", &kpmp_metrics::path_steps_before},
            {"shortcut_time_s", "shortcut_time_s REAL", &kpmp_metrics::shortcut_time_s},
            {"shortcut_edits", "shortcut_edits INTEGER", &kpmp_metrics::shortcut_edits},
            {"energy_before_j", "energy_before_j REAL", &kpmp_metrics::energy_before_j},
            {"mean_power_before_w", "mean_power_before_w REAL", &kpmp_metrics::mean_power_before_w},
            {"peak_step_power_before_w", "peak_step_power_before_w REAL", &kpmp_metrics::peak_step_power_before_w},
            {"object_travel_before_m", "object_travel_before_m REAL", &kpmp_metrics::object_travel_before_m},
            {"peak_object_speed_before_m_s", "peak_object_speed_before_m_s REAL", &kpmp_metrics::peak_object_speed_before_m_s},
            {"contact_time_before_s", "contact_time_before_s REAL", &kpmp_metrics::contact_time_before_s},
            {"objects_to_place", "objects_to_place INTEGER", &kpmp_metrics::objects_to_place},
            {"objects_placed", "objects_placed INTEGER", &kpmp_metrics::objects_placed},
            {"place_error_max_m", "place_error_max_m REAL", &kpmp_metrics::place_error_max_m},
            // --robustness: the solved plan in fresh drawn worlds (kpmp_robustness; 0 samples: not asked).
            {"robust_samples", "robust_samples INTEGER", &kpmp_robustness::samples},
            {"robust_succeeded", "robust_succeeded INTEGER", &kpmp_robustness::succeeded},
            {"robust_reached_goal", "robust_reached_goal INTEGER", &kpmp_robustness::reached_goal},
            {"robust_broke_rule", "robust_broke_rule INTEGER", &kpmp_robustness::broke_rule},
            {"robust_success_share", "robust_success_share REAL", &kpmp_robustness::success_share},
            {"robust_success_low", "robust_success_low REAL", &kpmp_robustness::success_low},
            {"robust_success_high", "robust_success_high REAL", &kpmp_robustness::success_high},
        };
        return fields;
    }
}  // namespace cli::bench
