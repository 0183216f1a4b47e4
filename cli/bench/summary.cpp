#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "reports.hpp"
#include "stats.hpp"

namespace cli::bench
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

        bool has(const Settings &s, const char *mode)
        {
            return std::find(s.modes.begin(), s.modes.end(), mode) != s.modes.end();
        }

        /// A metric over the solved runs.
        std::vector<double> ofSolved(const std::vector<const RunResult *> &runs, double kpmp_metrics::*field)
        {
            std::vector<double> v;
            for (const RunResult *r : runs)
                if (r->m.exact)
                    v.push_back(r->m.*field);
            return v;
        }

        /// The median of a metric over the solved runs.
        double medianOfSolved(const std::vector<const RunResult *> &runs, double kpmp_metrics::*field)
        {
            return median(ofSolved(runs, field));
        }

        /// Every run's planning time (an unsolved run's is the time it was given).
        std::vector<double> planningTimes(const std::vector<const RunResult *> &runs)
        {
            std::vector<double> t;
            for (const RunResult *r : runs)
                t.push_back(r->m.planning_time_s);
            return t;
        }

        /// "lo–hi": the bootstrap interval of a ratio of medians (stats.hpp).
        std::string intervalCell(const std::vector<double> &k, const std::vector<double> &b)
        {
            const Interval i = medianRatioInterval(k, b);
            if (std::isnan(i.lo) || std::isnan(i.hi))
                return "-";
            char text[64];
            std::snprintf(text, sizeof text, "%.2f–%.2f", i.lo, i.hi);
            return text;
        }

        std::string cell(double v, const char *format)
        {
            if (std::isnan(v))
                return "-";
            char text[64];
            std::snprintf(text, sizeof text, format, v);
            return text;
        }

        std::string row(const std::vector<std::string> &cells)
        {
            std::string out = "|";
            for (const std::string &c : cells)
                out += " " + c + " |";
            return out + "\n";
        }

        std::string rule(std::size_t columns)
        {
            std::string out = "|";
            for (std::size_t i = 0; i < columns; ++i)
                out += "---|";
            return out + "\n";
        }

        /// A claim of the paper checked on one pair: "yes", "no", or "-" when a side has no solved run.
        std::string verdict(double kappa, double baseline, const std::function<bool(double, double)> &holds)
        {
            if (std::isnan(kappa) || std::isnan(baseline))
                return "-";
            return holds(kappa, baseline) ? "yes" : "no";
        }
    }  // namespace

    std::vector<const RunResult *> select(const std::vector<RunResult> &results, std::size_t scene,
                                          const std::string &planner, const std::string &mode)
    {
        std::vector<const RunResult *> out;
        for (const RunResult &r : results)
            if (r.spec.scene == scene && r.spec.planner == planner && r.spec.mode == mode)
                out.push_back(&r);
        return out;
    }

    double meanPowerOfSolved(const std::vector<const RunResult *> &runs, double kpmp_metrics::*power)
    {
        double sum = 0.0;
        int n = 0;
        for (const RunResult *r : runs)
            if (r->m.exact)
                sum += r->m.*power, ++n;
        return n ? sum / n : kNaN;
    }

    double medianTime(const std::vector<const RunResult *> &runs)
    {
        return median(planningTimes(runs));
    }

    double successRate(const std::vector<const RunResult *> &runs)
    {
        int ok = 0;
        for (const RunResult *r : runs)
            ok += r->m.exact && r->m.replay_ok;
        return runs.empty() ? kNaN : 100.0 * ok / runs.size();
    }

    namespace
    {
        /// The figures a claims table compares: the final path's or the planned one's.
        struct PathFields
        {
            const char *title;  ///< the table's heading after "kappa against <baseline>"
            double kpmp_metrics::*power, kpmp_metrics::*meanPower, kpmp_metrics::*peakObjectSpeed,
                kpmp_metrics::*objectTravel;
            bool search;  ///< also the search's claims (planning time, success), which the path does not change
        };
        const PathFields kFinalPath{"", &kpmp_metrics::power, &kpmp_metrics::mean_power_w,
                                    &kpmp_metrics::peak_object_speed_m_s, &kpmp_metrics::object_travel_m, true};
        const PathFields kPlannedPath{", as planned (before shortcutting)", &kpmp_metrics::power_before,
                                      &kpmp_metrics::mean_power_before_w, &kpmp_metrics::peak_object_speed_before_m_s,
                                      &kpmp_metrics::object_travel_before_m, false};

        std::string claimsTable(const Settings &s, const std::vector<RunResult> &results, const char *subject,
                                const char *baseline, const PathFields &f)
        {
            std::string out = std::string("\n## ") + subject + " against " + baseline + f.title + "\n\n";
            if (f.search)
                out += std::string("Ratios ") + subject + " / baseline. Claims: less power (P and mean power), planning time no longer, "
                       "success no lower, objects pushed smoothly (peak object speed at most half). \"95 %\": a "
                       "bootstrap interval of the ratio of medians over the seeds (docs/metrics.md); an interval "
                       "that contains 1 does not tell the two apart.\n\n";
            else
                out += "The same path claims on the paths as the planners returned them: the paper's planners do "
                       "not shortcut, and shortcutting edits both sides' paths.\n\n";
            std::vector<std::string> head = {"scene", "planner", "P k/b", "mean power k/b", "mean power 95 %"};
            if (f.search)
                head.insert(head.end(), {"time k/b", "time 95 %", "solved % k - b"});
            head.insert(head.end(), {"peak object speed k/b", "object travel k/b", "less power"});
            if (f.search)
                head.insert(head.end(), {"time <=", "success >="});
            head.push_back("speed <= 1/2");
            out += row(head) + rule(head.size());
            for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
                for (const std::string &planner : s.planners)
                {
                    const auto k = select(results, sc, planner, subject);
                    const auto b = select(results, sc, planner, baseline);
                    const double pk = meanPowerOfSolved(k, f.power), pb = meanPowerOfSolved(b, f.power);
                    const double mk = medianOfSolved(k, f.meanPower), mb = medianOfSolved(b, f.meanPower);
                    const double tk = medianTime(k), tb = medianTime(b);
                    const double vk = medianOfSolved(k, f.peakObjectSpeed), vb = medianOfSolved(b, f.peakObjectSpeed);
                    const double dk = medianOfSolved(k, f.objectTravel), db = medianOfSolved(b, f.objectTravel);
                    const double sk = successRate(k), sb = successRate(b);
                    const bool lessPower = pk < pb && mk < mb;
                    std::vector<std::string> cells = {
                        s.sceneNames[sc], planner, cell(pk / pb, "%.2f"), cell(mk / mb, "%.2f"),
                        intervalCell(ofSolved(k, f.meanPower), ofSolved(b, f.meanPower))};
                    if (f.search)
                        cells.insert(cells.end(), {cell(tk / tb, "%.2f"), intervalCell(planningTimes(k), planningTimes(b)),
                                                   cell(sk - sb, "%+.0f")});
                    cells.insert(cells.end(), {cell(vk / vb, "%.2f"), cell(dk / db, "%.2f"),
                                               std::isnan(pk + pb + mk + mb) ? "-" : lessPower ? "yes" : "no"});
                    if (f.search)
                        cells.insert(cells.end(), {verdict(tk, tb, std::less_equal<double>()),
                                                   verdict(sk, sb, std::greater_equal<double>())});
                    cells.push_back(verdict(vk, vb, [](double a, double c) { return a <= 0.5 * c; }));
                    out += row(cells);
                }
            return out;
        }
    }  // namespace

    std::string summaryTable(const Settings &s, const std::vector<RunResult> &results)
    {
        // docs/metrics.md defines each figure.
        std::string out = "## Runs\n\nMedians over the solved runs; P averaged over them as in the paper.\n\n";
        out += row({"scene", "planner", "mode", "solved %", "P W (avg)", "median time s", "mean power W",
                    "peak step power W", "path duration s", "object travel m", "peak object speed m/s",
                    "contact time s"});
        out += rule(12);
        for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
            for (const std::string &planner : s.planners)
                for (const std::string &mode : s.modes)
                {
                    const auto runs = select(results, sc, planner, mode);
                    out += row({s.sceneNames[sc], planner, mode, cell(successRate(runs), "%.0f"),
                                cell(meanPowerOfSolved(runs), "%.1f"), cell(medianTime(runs), "%.3f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::mean_power_w), "%.2f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::peak_step_power_w), "%.1f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::path_duration_s), "%.1f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::object_travel_m), "%.2f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::peak_object_speed_m_s), "%.2f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::contact_time_s), "%.1f")});
                }

        // The paper's claims, kappa against each baseline the campaign ran:
        // on the final paths, then on the paths as the planners found them
        // (the paper has no shortcutting, and shortcutting changes both sides).
        for (const char *subject : {"kappa", "kappa-first"})
            if (has(s, subject))
                for (const char *baseline : {"plain", "plain-narrow"})
                    if (has(s, baseline))
                    {
                        out += claimsTable(s, results, subject, baseline, kFinalPath);
                        out += claimsTable(s, results, subject, baseline, kPlannedPath);
                    }

        // Objects to place: how many ended in their places, over every run (solved or not).
        bool placing = false;
        for (const RunResult &r : results)
            placing = placing || r.m.objects_to_place > 0;
        if (placing)
        {
            out += "\n## Objects to place\n\nOver all runs, solved or not: the objects resting in their places at the "
                   "path's end, and the largest distance of an object from its place there (docs/metrics.md).\n\n";
            out += row({"scene", "planner", "mode", "runs", "solved %", "objects placed (mean)", "of",
                        "median place error max m"});
            out += rule(8);
            for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
                for (const std::string &planner : s.planners)
                    for (const std::string &mode : s.modes)
                    {
                        const auto runs = select(results, sc, planner, mode);
                        double placed = 0.0;
                        std::size_t of = 0;
                        std::vector<double> errors;
                        for (const RunResult *r : runs)
                        {
                            placed += static_cast<double>(r->m.objects_placed);
                            of = std::max(of, r->m.objects_to_place);
                            errors.push_back(r->m.place_error_max_m);
                        }
                        out += row({s.sceneNames[sc], planner, mode, std::to_string(runs.size()),
                                    cell(successRate(runs), "%.0f"),
                                    cell(runs.empty() ? kNaN : placed / static_cast<double>(runs.size()), "%.1f"),
                                    std::to_string(of), cell(median(errors), "%.3f")});
                    }
        }

        // Robustness: the solved plans in fresh drawn worlds.
        bool robustness = false;
        for (const RunResult &r : results)
            robustness = robustness || r.robustness.samples > 0;
        if (robustness)
        {
            out += "\n## Robustness\n\nEach solved plan played in " + std::to_string(s.robustnessWorlds) +
                   " fresh worlds drawn from the uncertainty (docs/robustness.md): the share that reach the goal "
                   "breaking no rule. Over the solved runs: the mean and the least share, how many plans succeed "
                   "in at least 90 % of their worlds, and the mean share that reach the goal, rules broken or "
                   "not.\n\n";
            out += row({"scene", "planner", "mode", "runs", "solved %", "median time s", "mean success %",
                        "least success %", "plans >= 90 %", "mean reached %"});
            out += rule(10);
            for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
                for (const std::string &planner : s.planners)
                    for (const std::string &mode : s.modes)
                    {
                        const auto runs = select(results, sc, planner, mode);
                        double share = 0.0, reached = 0.0, least = kNaN;
                        std::size_t played = 0, holding = 0;
                        for (const RunResult *r : runs)
                        {
                            const kpmp_robustness &b = r->robustness;
                            if (b.samples == 0)
                                continue;
                            ++played;
                            share += b.success_share;
                            reached += static_cast<double>(b.reached_goal) / static_cast<double>(b.samples);
                            least = std::isnan(least) ? b.success_share : std::min(least, b.success_share);
                            holding += b.success_share >= 0.9 ? 1 : 0;
                        }
                        const double n = played ? static_cast<double>(played) : kNaN;
                        out += row({s.sceneNames[sc], planner, mode, std::to_string(runs.size()),
                                    cell(successRate(runs), "%.0f"), cell(medianTime(runs), "%.3f"),
                                    cell(100.0 * share / n, "%.1f"), cell(100.0 * least, "%.1f"),
                                    std::to_string(holding) + "/" + std::to_string(played),
                                    cell(100.0 * reached / n, "%.1f")});
                    }
        }

        // Shortcutting: the path as the planner found it against the final one.
        out += "\n## Shortcutting\n\nMedians over the solved runs.\n\n";
        out += row({"scene", "planner", "mode", "duration before s", "after s", "change %", "P before W", "after W",
                    "change %", "shortcut time s", "planning time s"});
        out += rule(11);
        for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
            for (const std::string &planner : s.planners)
                for (const std::string &mode : s.modes)
                {
                    const auto runs = select(results, sc, planner, mode);
                    const double d0 = medianOfSolved(runs, &kpmp_metrics::path_duration_before_s),
                                 d1 = medianOfSolved(runs, &kpmp_metrics::path_duration_s);
                    const double p0 = medianOfSolved(runs, &kpmp_metrics::power_before),
                                 p1 = medianOfSolved(runs, &kpmp_metrics::power);
                    out += row({s.sceneNames[sc], planner, mode, cell(d0, "%.1f"), cell(d1, "%.1f"),
                                cell(100.0 * (d1 / d0 - 1.0), "%+.0f"), cell(p0, "%.1f"), cell(p1, "%.1f"),
                                cell(100.0 * (p1 / p0 - 1.0), "%+.0f"),
                                cell(medianOfSolved(runs, &kpmp_metrics::shortcut_time_s), "%.3f"),
                                cell(medianTime(runs), "%.3f")});
                }
        return out;
    }
}  // namespace cli::bench
