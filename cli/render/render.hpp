#pragma once
// Pictures of a scene and its plan: SVG, and a self-contained HTML page that
// plays the replayed trajectory. They read what the C ABI hands out (the
// scene's geometry and knowledge JSON, the solution JSON with its path).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cli::render
{
    struct Input
    {
        nlohmann::json geometry;   ///< kpmp_scene_geometry_json
        nlohmann::json knowledge;  ///< kpmp_scene_knowledge_json
        nlohmann::json solution;   ///< kpmp_solution_json with the path (and tree); null: the scene alone
    };

    /// What the SVG draws: everything, or only what stands still along the plan (the
    /// animation page draws the objects, their mRegions, the robot and its path moving;
    /// the legend names them all the same).
    enum class Layers
    {
        All,
        StillOnly
    };

    std::string sceneSvg(const Input &in, Layers layers = Layers::All);
    std::string animationHtml(const Input &in);

    /// Pixels per metre: the workspace's longer side is 900 px.
    double pictureScale(const nlohmann::json &geometry);
    /// An object's name's font size: as wide as the object where that is legible (7 to 11 px).
    double labelSize(const nlohmann::json &shape, const std::string &name, double scale);
    /// Whether object `name` moves along `path` (a millimetre or a hundredth of a radian);
    /// the pictures draw the way of those that do, and leave out those that stay put.
    bool objectMoves(const nlohmann::json &path, const std::string &name);
    /// The movable objects' names, in the scene file's order.
    std::vector<std::string> movableNames(const nlohmann::json &geometry);
    /// Text safe inside SVG and HTML.
    std::string escape(const std::string &s);
}  // namespace cli::render
