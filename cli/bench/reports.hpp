#pragma once
// The files a benchmark writes: OMPL benchmark logs, a CSV of all runs, a
// summary table, and SVG charts.
#include <string>
#include <vector>

#include "bench_types.hpp"

namespace cli::bench
{
    /// One log per scene in the format ompl_benchmark_statistics reads (the
    /// one ompl::tools::Benchmark writes), with kpmp's own per-run fields.
    void writeOmplLog(const std::string &path, std::size_t scene, const Settings &s,
                      const std::vector<RunResult> &results, double totalSeconds);
    void writeCsv(const std::string &path, const Settings &s, const std::vector<RunResult> &results);
    /// summary.md: per configuration the figures of docs/metrics.md, kappa against each baseline
    /// with the paper's claims checked, and shortcutting before and after.
    std::string summaryTable(const Settings &s, const std::vector<RunResult> &results);

    /// Bars of `measure` per planner and mode, on round ticks; with `spread`, each bar's whisker
    /// spans the interquartile range of the values it gives per run.
    void writeBarChart(const std::string &path, const std::string &title, const std::string &unit,
                       const Settings &s, const std::vector<RunResult> &results, std::size_t scene,
                       double (*measure)(const std::vector<const RunResult *> &runs),
                       std::vector<double> (*spread)(const std::vector<const RunResult *> &runs) = nullptr);
    /// Power along the lowest-power solved path of each mode, log scale, one panel per planner.
    void writePowerAlongPathChart(const std::string &path, const Settings &s, const std::vector<RunResult> &results,
                                  std::size_t scene);

    /// P averaged over the solved runs, as the paper does (`power_before`: the planned paths').
    double meanPowerOfSolved(const std::vector<const RunResult *> &runs,
                             double kpmp_metrics::*power = &kpmp_metrics::power);
    double medianTime(const std::vector<const RunResult *> &runs);
    double successRate(const std::vector<const RunResult *> &runs);

    /// The runs of one scene, planner and mode.
    std::vector<const RunResult *> select(const std::vector<RunResult> &results, std::size_t scene,
                                          const std::string &planner, const std::string &mode);
}  // namespace cli::bench
