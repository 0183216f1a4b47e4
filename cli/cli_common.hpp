#pragma once
// What every kpmp subcommand shares: exit codes, error reporting, number parsing.
#include <functional>
#include <string>
#include <vector>

#include "kpmp/kpmp.h"

namespace cli
{
    constexpr int kExitSolved = 0, kExitUnsolved = 1, kExitBadInput = 2;

    /// The command being run (`kpmp COMMAND`), for the hint an error prints.
    void setCommand(const std::string &command);
    /// Prints `command`'s usage ("": every command's) to stdout; false for no such command.
    bool printUsage(const std::string &command);
    /// Prints `message` and a hint to `kpmp COMMAND --help` to stderr; returns kExitBadInput.
    int usageError(const std::string &message);
    /// Prints the library's status and message to stderr; returns kExitBadInput.
    int libraryError(kpmp_status status, const std::string &context = "");
    bool parseNumber(const char *text, double &out);
    bool parseWhole(const char *text, long long lo, long long hi, long long &out);

    int planCommand(const std::vector<std::string> &args);
    int knowledgeCommand(const std::vector<std::string> &args);
    int benchCommand(const std::vector<std::string> &args);
    int renderCommand(const std::vector<std::string> &args);
    int plannersCommand(const std::vector<std::string> &args);
    int generateCommand(const std::vector<std::string> &args);
    int replayCommand(const std::vector<std::string> &args);
    int robustnessCommand(const std::vector<std::string> &args);
    /// A file's whole text into `out`; false when it cannot be read.
    bool readFile(const std::string &path, std::string &out);

    /// A C ABI call that reports on a plan's result (its JSON text) in a scene, as JSON text.
    using PlanReport = std::function<kpmp_status(const kpmp_scene *scene, const std::string &result, char **report)>;
    /// What `kpmp replay` and `kpmp robustness` share: loads `files`, a SCENE file and a RESULT.json
    /// (from kpmp plan --json --trace), has `make` report on them and puts the report's text in
    /// `report`. Returns kExitSolved, or the exit code of the error it printed (`command` names it).
    int reportOnPlan(const std::string &command, const std::vector<std::string> &files, const PlanReport &make,
                     std::string &report);

    /// "KEY=VALUE" of --param into its key and number.
    bool parseParam(const std::string &text, std::string &key, double &value);
    /// "duration", "power" or "balanced", as kpmp_shortcut_cost_name() says them.
    bool parseShortcutCost(const std::string &text, kpmp_shortcut_cost &out);
}  // namespace cli
