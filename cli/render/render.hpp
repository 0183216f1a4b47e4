#pragma once
// Pictures of a scene and its plan: SVG, and a self-contained HTML page that
// plays the replayed trajectory. They read what the C ABI hands out (the
// scene's geometry and knowledge JSON, the solution JSON with its path).
#include <string>

#include <nlohmann/json.hpp>

namespace cli::render
{
    struct Input
    {
        nlohmann::json geometry;   ///< kpmp_scene_geometry_json
        nlohmann::json knowledge;  ///< kpmp_scene_knowledge_json
        nlohmann::json solution;   ///< kpmp_solution_json with the path (and tree); null: the scene alone
    };

    std::string sceneSvg(const Input &in);
    std::string animationHtml(const Input &in);
}  // namespace cli::render
