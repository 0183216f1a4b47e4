#pragma once
// How each thing in a picture is drawn, in one place for the SVG and the animation page:
// an object's colour (by its index in the scene file, so the same object has the same colour
// in every picture of its scene), the outline that shows its class, the colour of each
// location class along the robot's path, and the legend's text for every kind of mark.
#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace cli::render
{
    // The paper draws fixed objects red; the goal and active mRegions are green.
    inline constexpr const char *kFixedColour = "#d62728";
    inline constexpr const char *kGoalColour = "#2ca02c";
    inline constexpr const char *kRobotOutline = "#333333";
    inline constexpr const char *kRobotStartFill = "#cccccc";
    inline constexpr const char *kRobotEndFill = "#888888";
    inline constexpr const char *kTreeColour = "#b8b8b8";

    /// Each object's fill, in the scene file's order, distinct within the scene and the same
    /// in every picture of it: an object whose name holds a colour word no other object's name
    /// holds ("yellow_box") is drawn in that colour; the others take, in order, ten colours far
    /// from the fixed red and the path's colours, then hues spread by the golden angle (red and
    /// green left out) for larger scenes.
    std::vector<std::string> objectColours(const std::vector<std::string> &names);

    /// The robot path's colour in a state of this location class ("move", "interaction",
    /// "contact", "plain").
    const char *locationColour(const std::string &location);

    /// The class an object is drawn as: its class at the start as κ's reasoning sees it
    /// ("free", "constrained"), or what the knowledge made of it ("too_heavy", "fixed").
    std::string drawnClass(const std::string &classification, const std::string &classNow);

    /// SVG attributes of an object's outline in class `drawnClass` (stroke, width, dashes).
    std::string classOutline(const std::string &drawnClass);

    /// SVG attributes of an mRegion's fill: active green, switched off hatched (`url(#hatch)`).
    std::string regionAttrs(bool active);

    /// SVG attributes of the robot as it moves (the animation's, and its legend entry).
    std::string movingRobotAttrs();

    /// SVG attributes that keep a name legible on any fill: a white halo behind its letters.
    std::string labelHaloAttrs();

    /// Kinds of marks, each named in the legend: "fixed", "tree", "region-active",
    /// "region-off", "object-<class>", "object-trajectory", "object-end", "place", "goal",
    /// "robot-start", "robot-end", "path-<location>".
    using MarkKinds = std::set<std::string>;

    /// `kinds` in the legend's order: the scene, the objects, the robot, its path.
    std::vector<std::string> legendOrder(const MarkKinds &kinds);

    /// The legend entry of mark kind `kind` at (x, y) (the text's baseline): a swatch that
    /// looks like the mark and its text, in a group with `data-legend="kind"`; `width` is set
    /// to the room it takes. A kind the legend does not know is written as "? kind" (the
    /// render test fails on it).
    std::string legendEntry(const std::string &kind, double x, double y, double &width);
}  // namespace cli::render
