#include <ctime>
#include <iterator>
#include <string>
#include <fstream>
#include <unistd.h>

#include "kpmp/kpmp.h"
#include "reports.hpp"
#include "run_fields.hpp"

namespace cli::bench
{
    namespace
    {
        // OMPL 1.5.2's ompl::base::PlannerStatus names, in enum order.
        const char *kStatusEnum =
            "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate "
            "solution|Exact solution|Crash|Abort";
        constexpr int kTimeout = 4, kApproximate = 5, kExact = 6, kCrash = 7;

        // The per-run properties besides runFields(): the configuration's and OMPL's status.
        const char *const kRunSpecFields[] = {"mode VARCHAR(16)", "seed INTEGER", "status ENUM"};

        std::string hostName()
        {
            char name[256] = "unknown";
            gethostname(name, sizeof name - 1);
            return name;
        }

        std::string isoNow()
        {
            char text[64];
            const std::time_t t = std::time(nullptr);
            std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", std::gmtime(&t));
            return text;
        }
    }  // namespace

    void writeOmplLog(const std::string &path, std::size_t scene, const Settings &s,
                      const std::vector<RunResult> &results, double totalSeconds)
    {
        std::ofstream out(path);
        out.precision(17);
        out << "kpmp version " << kpmp_version_string() << "\n";
        out << "Experiment " << s.sceneNames[scene] << "\n";
        out << "Running on " << hostName() << "\n";
        out << "Starting at " << isoNow() << "\n";
        out << "<<<|\nkpmp bench: scene " << s.scenePaths[scene] << ", seeds " << s.seed << " to "
            << s.seed + s.runs - 1 << ", " << s.threads << " threads, shortcutting "
            << (s.shortcutBudget < 0 ? std::string("off")
                                     : std::string("for ") + kpmp_shortcut_cost_name(s.shortcutCost) + " within " +
                                           (s.shortcutBudget > 0 ? std::to_string(s.shortcutBudget) + " steps"
                                                                 : std::string("the search's propagations")))
            << "\n|>>>\n";
        out << s.seed << " is the random seed\n";
        out << s.timeLimit << " seconds per run\n";
        out << 0 << " MB per run\n";
        out << s.runs << " runs per planner\n";
        out << totalSeconds << " seconds spent to collect the data\n";
        out << "1 enum type\n" << kStatusEnum << "\n";
        out << s.planners.size() * s.modes.size() << " planners\n";
        for (const std::string &mode : s.modes)
            for (const std::string &planner : s.planners)
            {
                out << label(mode, planner) << "\n";
                out << "0 common properties\n";
                out << runFields().size() + std::size(kRunSpecFields) << " properties for each run\n";
                for (const RunField &f : runFields())
                    out << f.omplName << "\n";
                for (const char *f : kRunSpecFields)
                    out << f << "\n";
                const std::vector<const RunResult *> runs = select(results, scene, planner, mode);
                out << runs.size() << " runs\n";
                for (const RunResult *r : runs)
                {
                    const int status =
                        !r->ok ? kCrash : r->m.exact ? kExact : r->m.approximate ? kApproximate : kTimeout;
                    for (const RunField &f : runFields())
                        out << f.value(*r) << "; ";
                    out << mode << "; " << r->spec.seed << "; " << status << "; \n";
                }
                out << ".\n";
            }
    }

    void writeCsv(const std::string &path, const Settings &s, const std::vector<RunResult> &results)
    {
        std::ofstream out(path);
        out.precision(17);
        // The columns of runs.json's runs, but the per-step arrays (step_power, step_duration_s).
        out << "index,scene,planner,mode,seed,ok";
        for (const RunField &f : runFields())
            out << "," << f.key;
        out << ",error\n";
        for (const RunResult &r : results)
        {
            std::string error = r.error;
            for (char &c : error)
                if (c == ',' || c == '\n' || c == '"')
                    c = ' ';
            out << r.index << "," << s.sceneNames[r.spec.scene] << "," << r.spec.planner << "," << r.spec.mode << ","
                << r.spec.seed << "," << (r.ok ? 1 : 0);
            for (const RunField &f : runFields())
                out << "," << f.value(r);
            out << "," << error << "\n";
        }
    }
}  // namespace cli::bench
