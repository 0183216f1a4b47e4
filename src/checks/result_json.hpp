#pragma once
// Reads a planning result back: the JSON kpmp_solution_json writes with its
// path (`kpmp plan --json --trace`), for the checks that replay it (kpmp
// replay, kpmp robustness). Every bad field is refused naming it
// ("result.path[3].force"), before any value reaches Box2D.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "robustness/robustness.hpp"
#include "paths/solution.hpp"
#include "planning/problem.hpp"

namespace kpmp
{
    /// The result document. Throws KPMP_E_PARSE for text that is not JSON, KPMP_E_INVALID_ARGUMENT
    /// for a document that is not an object.
    nlohmann::json parseResult(const std::string &text);
    /// Its "mode".
    kpmp_mode resultMode(const nlohmann::json &doc);
    /// Its normalised controls ("controls"), `dims` numbers each.
    std::vector<Segment> resultControls(const nlohmann::json &doc, unsigned dims);
    /// The forces and torques of its path, step by step ("path"), as `problem`'s robot applies them.
    std::vector<PlayedStep> resultPlayedSteps(const nlohmann::json &doc, const Problem &problem);
}  // namespace kpmp
