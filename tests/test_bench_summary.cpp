// The bench summary's claims tables (cli/bench/summary.cpp): the final paths'
// figures in "kappa against <baseline>", the planned paths' `_before`
// figures in its "as planned" twin, each ratio and verdict from the runs.
#include <string>
#include <vector>

#include "reports.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace cli::bench;

namespace
{
    struct Path
    {
        double power, meanPower, peakObjectSpeed, objectTravel;
    };

    RunResult run(const char *mode, std::uint32_t seed, double time, const Path &final, const Path &planned)
    {
        RunResult r;
        r.ok = true;
        r.spec = {0, "kpiece", mode, seed};
        r.m.struct_size = sizeof r.m;
        r.m.solved = r.m.exact = r.m.replay_ok = 1;
        r.m.planning_time_s = time;
        r.m.power = final.power;
        r.m.mean_power_w = final.meanPower;
        r.m.peak_object_speed_m_s = final.peakObjectSpeed;
        r.m.object_travel_m = final.objectTravel;
        r.m.power_before = planned.power;
        r.m.mean_power_before_w = planned.meanPower;
        r.m.peak_object_speed_before_m_s = planned.peakObjectSpeed;
        r.m.object_travel_before_m = planned.objectTravel;
        return r;
    }

    void test_claims_on_final_and_planned_paths(void **)
    {
        Settings s;
        s.sceneNames = {"s"};
        s.planners = {"kpiece"};
        s.modes = {"kappa", "plain"};
        std::vector<RunResult> results;
        for (std::uint32_t seed = 1; seed <= 3; ++seed)
        {
            // Final: kappa has half the P, a quarter of the mean power, and pushes 0.5 against 0.6 m/s.
            // Planned: kappa has 1.5 times the P, half the mean power, and pushes 0.4 against 1.0 m/s.
            results.push_back(run("kappa", seed, 0.1, {100.0, 1.0, 0.5, 1.0}, {300.0, 2.0, 0.4, 1.0}));
            results.push_back(run("plain", seed, 0.2, {200.0, 4.0, 0.6, 1.0}, {200.0, 4.0, 1.0, 2.0}));
        }
        const std::string summary = summaryTable(s, results);
        const std::string finalRow =
            "| s | kpiece | 0.50 | 0.25 | 0.25–0.25 | 0.50 | 0.50–0.50 | +0 | 0.83 | 1.00 | yes | yes | yes | no |\n";
        const std::string plannedRow = "| s | kpiece | 1.50 | 0.50 | 0.50–0.50 | 0.40 | 0.50 | no | yes |\n";
        const std::size_t finalTable = summary.find("## kappa against plain\n");
        const std::size_t plannedTable = summary.find("## kappa against plain, as planned (before shortcutting)\n");
        assert_true(finalTable != std::string::npos && plannedTable != std::string::npos);
        assert_true(summary.find(finalRow, finalTable) < plannedTable);
        assert_true(summary.find(plannedRow, plannedTable) != std::string::npos);
        // No plain-narrow runs: no table against it.
        assert_true(summary.find("plain-narrow") == std::string::npos);
    }
    void test_objects_placed_over_all_runs(void **)
    {
        Settings s;
        s.sceneNames = {"s"};
        s.planners = {"kpiece"};
        s.modes = {"kappa"};
        std::vector<RunResult> results;
        // Two objects to place: a run with both in (0.1 m off at most), one unsolved with one in (0.9 m).
        results.push_back(run("kappa", 1, 0.1, {100.0, 1.0, 0.5, 1.0}, {100.0, 1.0, 0.5, 1.0}));
        results.back().m.objects_to_place = 2;
        results.back().m.objects_placed = 2;
        results.back().m.place_error_max_m = 0.1;
        results.push_back(run("kappa", 2, 60.0, {100.0, 1.0, 0.5, 1.0}, {100.0, 1.0, 0.5, 1.0}));
        results.back().m.solved = results.back().m.exact = 0;
        results.back().m.objects_to_place = 2;
        results.back().m.objects_placed = 1;
        results.back().m.place_error_max_m = 0.9;
        const std::string summary = summaryTable(s, results);
        const std::size_t table = summary.find("## Objects to place\n");
        assert_true(table != std::string::npos);
        assert_true(summary.find("| s | kpiece | kappa | 2 | 50 | 1.5 | 2 | 0.500 |\n", table) != std::string::npos);
        // Without objects to place there is no such table.
        results[0].m.objects_to_place = results[1].m.objects_to_place = 0;
        assert_true(summaryTable(s, results).find("## Objects to place") == std::string::npos);
    }
    void test_robustness_over_the_solved_plans(void **)
    {
        Settings s;
        s.sceneNames = {"s"};
        s.planners = {"kpiece"};
        s.modes = {"kappa"};
        s.robustnessWorlds = 200;
        std::vector<RunResult> results;
        // Two solved plans played in 200 worlds each (95 % and 80 % succeed; 98 % and 90 % reach
        // the goal), and one unsolved run with none.
        const auto played = [](RunResult &r, std::size_t succeeded, std::size_t reached) {
            r.robustness.samples = 200;
            r.robustness.succeeded = succeeded;
            r.robustness.reached_goal = reached;
            r.robustness.success_share = static_cast<double>(succeeded) / 200.0;
        };
        results.push_back(run("kappa", 1, 0.5, {100.0, 1.0, 0.5, 1.0}, {100.0, 1.0, 0.5, 1.0}));
        played(results.back(), 190, 196);
        results.push_back(run("kappa", 2, 1.5, {100.0, 1.0, 0.5, 1.0}, {100.0, 1.0, 0.5, 1.0}));
        played(results.back(), 160, 180);
        results.push_back(run("kappa", 3, 60.0, {100.0, 1.0, 0.5, 1.0}, {100.0, 1.0, 0.5, 1.0}));
        results.back().m.solved = results.back().m.exact = 0;
        const std::string summary = summaryTable(s, results);
        const std::size_t table = summary.find("## Robustness\n");
        assert_true(table != std::string::npos);
        assert_true(summary.find("| s | kpiece | kappa | 3 | 67 | 1.500 | 87.5 | 80.0 | 1/2 | 94.0 |\n", table) !=
                    std::string::npos);
        // Without --robustness there is no such table.
        for (RunResult &r : results)
            r.robustness.samples = 0;
        assert_true(summaryTable(s, results).find("## Robustness") == std::string::npos);
    }
}  // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_claims_on_final_and_planned_paths),
        cmocka_unit_test(test_objects_placed_over_all_runs),
        cmocka_unit_test(test_robustness_over_the_solved_plans),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
