#include <ctime>
#include <fstream>
#include <unistd.h>

#include "kpmp/kpmp.h"
#include "reports.hpp"

namespace cli::bench
{
    namespace
    {
        // OMPL 1.5.2's ompl::base::PlannerStatus names, in enum order.
        const char *kStatusEnum =
            "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate "
            "solution|Exact solution|Crash|Abort";
        constexpr int kTimeout = 4, kApproximate = 5, kExact = 6, kCrash = 7;

        // Per-run fields: name and SQL type, as ompl_benchmark_statistics expects.
        const char *const kFields[] = {"approximate solution BOOLEAN",
                                       "energy REAL",
                                       "goal distance REAL",
                                       "graph states INTEGER",
                                       "mode VARCHAR(16)",
                                       "path duration REAL",
                                       "path steps INTEGER",
                                       "power REAL",
                                       "propagations INTEGER",
                                       "propagations contact INTEGER",
                                       "propagations interaction INTEGER",
                                       "propagations move INTEGER",
                                       "replay ok BOOLEAN",
                                       "seed INTEGER",
                                       "solved BOOLEAN",
                                       "status ENUM",
                                       "time REAL"};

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
            << s.seed + s.runs - 1 << ", " << s.threads << " threads\n|>>>\n";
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
                out << sizeof kFields / sizeof kFields[0] << " properties for each run\n";
                for (const char *f : kFields)
                    out << f << "\n";
                const std::vector<const RunResult *> runs = select(results, scene, planner, mode);
                out << runs.size() << " runs\n";
                for (const RunResult *r : runs)
                {
                    const int status = !r->ok ? kCrash : r->exact ? kExact : r->approximate ? kApproximate : kTimeout;
                    out << r->approximate << "; " << r->energy << "; " << r->goalDistance << "; "
                        << r->treeStates << "; " << mode << "; " << r->pathDuration << "; " << r->pathSteps << "; "
                        << r->power << "; " << r->propagations << "; " << r->propagationsContact << "; "
                        << r->propagationsInteraction << "; " << r->propagationsMove << "; " << r->replayOk << "; " << r->spec.seed << "; "
                        << r->exact << "; " << status << "; " << r->planningTime << "; \n";
                }
                out << ".\n";
            }
    }

    void writeCsv(const std::string &path, const Settings &s, const std::vector<RunResult> &results)
    {
        std::ofstream out(path);
        out.precision(17);
        out << "scene,planner,mode,seed,solved,exact,approximate,planning_time_s,power,energy_j,path_duration_s,path_steps,"
               "replay_ok,tree_states,propagations,propagations_move,propagations_interaction,propagations_contact,"
               "power_before,path_duration_before_s,shortcut_time_s,error\n";
        for (const RunResult &r : results)
        {
            std::string error = r.error;
            for (char &c : error)
                if (c == ',' || c == '\n' || c == '"')
                    c = ' ';
            out << s.sceneNames[r.spec.scene] << "," << r.spec.planner << "," << r.spec.mode << "," << r.spec.seed
                << "," << r.solved << "," << r.exact << "," << r.approximate << "," << r.planningTime << "," << r.power << "," << r.energy
                << "," << r.pathDuration << "," << r.pathSteps << "," << r.replayOk << "," << r.treeStates << ","
                << r.propagations << "," << r.propagationsMove << "," << r.propagationsInteraction << ","
                << r.propagationsContact << "," << r.powerBefore << "," << r.pathDurationBefore << ","
                << r.shortcutTime << "," << error << "\n";
        }
    }
}  // namespace cli::bench
