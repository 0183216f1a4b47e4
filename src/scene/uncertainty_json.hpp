#pragma once
// Reads what a scene says it does not know exactly (docs/scene-format.md,
// "Uncertainty"): an "uncertainty" object of spreads, on a movable object, on
// the robot, or scene-wide for every object. Every bad value is refused
// naming its field, before anything is drawn from it.
#include <string>

#include "scene/json_reader.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// What a spread of `quantity` ("mass", "ground_friction", "position", "heading") may not
    /// say, by both of its readers (the scene's JSON, the ontology): which part of it is wrong
    /// ("uniform", "gaussian", "relative") and why; an empty message when nothing is.
    struct SpreadProblem
    {
        std::string field, message;
    };
    SpreadProblem spreadProblem(const Spread &s, const std::string &quantity);

    /// One body's spreads from `r`, an object with "mass", "ground_friction", "position",
    /// "heading" (each optional). The robot may state only what its kind simulates: its
    /// kind checks that (validateRobot).
    BodyUncertainty readBodyUncertainty(const JsonReader &r);

    /// `base` with what `over` gives laid on it, spread by spread.
    BodyUncertainty overlay(const BodyUncertainty &base, const BodyUncertainty &over);

    /// A scene-wide block {"objects": {...}, "robot": {...}} (`r`): "objects" gives every
    /// object the spreads it does not state itself (`overrideObjects`: it replaces theirs,
    /// as a what-if given at run time does); "robot" gives the robot's.
    void applyUncertaintyBlock(const JsonReader &r, Scene &scene, bool overrideObjects);

    /// The same from JSON text given at run time (kpmp robustness --uncertainty, the C ABI):
    /// it replaces the scene's spreads where it gives one. Throws KPMP_E_PARSE for text that
    /// is not JSON, KPMP_E_SCENE naming the bad field ("uncertainty.objects.mass.uniform").
    /// The robot's spreads are its kind's to check (validateRobot) before any is drawn.
    void applyUncertaintyText(Scene &scene, const std::string &json);
}  // namespace kpmp
