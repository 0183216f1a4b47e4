#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "reports.hpp"

namespace cli::bench
{
    std::vector<const RunResult *> select(const std::vector<RunResult> &results, std::size_t scene,
                                          const std::string &planner, const std::string &mode)
    {
        std::vector<const RunResult *> out;
        for (const RunResult &r : results)
            if (r.spec.scene == scene && r.spec.planner == planner && r.spec.mode == mode)
                out.push_back(&r);
        return out;
    }

    double meanPowerOfSolved(const std::vector<const RunResult *> &runs)
    {
        double sum = 0.0;
        int n = 0;
        for (const RunResult *r : runs)
            if (r->exact)
                sum += r->power, ++n;
        return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
    }

    double medianTime(const std::vector<const RunResult *> &runs)
    {
        std::vector<double> t;
        for (const RunResult *r : runs)
            t.push_back(r->planningTime);
        if (t.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(t.begin(), t.end());
        return t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
    }

    double successRate(const std::vector<const RunResult *> &runs)
    {
        int ok = 0;
        for (const RunResult *r : runs)
            ok += r->exact && r->replayOk;
        return runs.empty() ? std::numeric_limits<double>::quiet_NaN() : 100.0 * ok / runs.size();
    }

    std::string summaryTable(const Settings &s, const std::vector<RunResult> &results)
    {
        std::string out;
        char line[512];
        const bool both = std::find(s.modes.begin(), s.modes.end(), "kappa") != s.modes.end() &&
                          std::find(s.modes.begin(), s.modes.end(), "plain") != s.modes.end();
        std::snprintf(line, sizeof line, "| %-16s | %-10s | %-5s | %9s | %12s | %12s |%s\n", "scene", "planner", "mode",
                      "solved %", "mean power W", "median time s", both ? " power k/p | time k/p |" : "");
        out += line;
        out += std::string("|") + std::string(18, '-') + "|" + std::string(12, '-') + "|" + std::string(7, '-') + "|" +
               std::string(11, '-') + "|" + std::string(14, '-') + "|" + std::string(14, '-') + "|" +
               (both ? std::string(11, '-') + "|" + std::string(10, '-') + "|" : "") + "\n";
        for (std::size_t sc = 0; sc < s.sceneNames.size(); ++sc)
            for (const std::string &planner : s.planners)
                for (const std::string &mode : s.modes)
                {
                    const auto runs = select(results, sc, planner, mode);
                    std::string ratios;
                    if (both && mode == "kappa")
                    {
                        const auto plain = select(results, sc, planner, "plain");
                        std::snprintf(line, sizeof line, " %9.3f | %8.3f |", meanPowerOfSolved(runs) / meanPowerOfSolved(plain),
                                      medianTime(runs) / medianTime(plain));
                        ratios = line;
                    }
                    else if (both)
                        ratios = std::string(11, ' ') + "|" + std::string(10, ' ') + "|";
                    std::snprintf(line, sizeof line, "| %-16s | %-10s | %-5s | %9.0f | %12.1f | %12.3f |%s\n",
                                  s.sceneNames[sc].c_str(), planner.c_str(), mode.c_str(), successRate(runs),
                                  meanPowerOfSolved(runs), medianTime(runs), ratios.c_str());
                    out += line;
                }
        return out;
    }
}  // namespace cli::bench
