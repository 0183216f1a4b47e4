#pragma once
// Robots and clutter that the randomized physics tests share (test_culling, test_touch_rules):
// the disc, the car and a three-link arm as scene JSON, and objects of every shape kind around a
// point: a long rod (where an off-centre hit spins fastest), a small box beside each end where
// the spin takes it, a hexagon, a circle and a turned box.
#include <string>

namespace clutter
{
    inline const std::string kRoom = R"({"min": [0, 0], "max": [12, 8]})";
    inline const std::string kArmRoom = R"({"min": [-2, -2], "max": [2, 2.5]})";
    inline const std::string kDisc = R"({"radius": 0.2, "mass": 2, "ground_friction": 0.05, "force_range": [0, 12],
                                         "max_force": 40, "max_speed": 4, "start": [1, 1]})";
    inline const std::string kCar = R"({"type": "car", "mass": 4, "start": [1, 1, 0], "chassis": {"length": 0.8,
                                        "width": 0.4}, "force_range": [0, 20], "max_force": 30, "max_speed": 4})";
    inline const std::string kArm = R"({"type": "arm", "base": [0.0, 0.0], "links": [{"length": 0.6, "width": 0.06,
        "mass": 1.0, "limits": [-0.2, 3.0], "start": -0.1}, {"length": 0.5, "width": 0.05, "mass": 0.8,
        "limits": [-2.6, 2.6], "start": 0.0}, {"length": 0.35, "width": 0.04, "mass": 0.5, "limits": [-2.6, 2.6],
        "start": 0.0}], "effector": {"length": 0.1, "width": 0.08, "mass": 0.2}, "max_joint_torque": 8.0,
        "max_moment": 0.5, "joint_friction": 0.3, "max_joint_speed": 3.0, "max_force": 20, "force_range": [0, 8],
        "max_speed": 3})";

    /// The objects around (cx, cy), as the elements of a scene's "movable" array (without the
    /// brackets), their names ending in `suffix`.
    inline std::string objectsAround(double cx, double cy, const std::string &suffix)
    {
        const auto at = [&](double dx, double dy, double th) {
            return "[" + std::to_string(cx + dx) + ", " + std::to_string(cy + dy) + ", " + std::to_string(th) + "]";
        };
        const std::string common = R"(, "ground_friction": 0.5, "class": "free"})";
        return R"({"name": "rod)" + suffix + R"(", "shape": {"type": "box", "width": 1.2, "depth": 0.1}, "pose": )" + at(0, 0, 0.3) +
               R"(, "mass": 0.6)" + common + R"(,
          {"name": "small)" + suffix + R"(", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": )" + at(0.50, 0.42, 0) +
               R"(, "mass": 0.3)" + common + R"(,
          {"name": "other_end)" + suffix + R"(", "shape": {"type": "box", "width": 0.2, "depth": 0.2}, "pose": )" + at(-0.50, -0.42, 0) +
               R"(, "mass": 0.3)" + common + R"(,
          {"name": "hexagon)" + suffix + R"(", "shape": {"type": "polygon", "vertices": [[0.2, 0], [0.1, 0.17], [-0.1, 0.17], [-0.2, 0],
            [-0.1, -0.17], [0.1, -0.17]]}, "pose": )" + at(-0.9, 0.15, 0.2) + R"(, "mass": 0.8)" + common + R"(,
          {"name": "circle)" + suffix + R"(", "shape": {"type": "circle", "radius": 0.18}, "pose": )" + at(0.75, -0.5, 0) +
               R"(, "mass": 0.5)" + common + R"(,
          {"name": "turned)" + suffix + R"(", "shape": {"type": "box", "width": 0.4, "depth": 0.3}, "pose": )" + at(-0.2, 0.75, 0.6) +
               R"(, "mass": 1.0)" + common;
    }

    /// The objects around (cx, cy), as a scene's "movable" array.
    inline std::string objectsAround(double cx, double cy)
    {
        return "[" + objectsAround(cx, cy, "") + "]";
    }

    /// A crowd: the objects around each point of a `columns` x `rows` lattice 2.6 m apart (six
    /// each), as a scene's "movable" array, and the workspace that holds it.
    inline std::string crowd(int columns, int rows, std::string &workspace)
    {
        std::string all;
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c)
                all += (all.empty() ? "" : ", ") +
                       objectsAround(2.0 + 2.6 * c, 2.0 + 2.6 * r, "_" + std::to_string(r * columns + c));
        workspace = R"({"min": [0, 0], "max": [)" + std::to_string(2.6 * columns + 1.4) + ", " +
                    std::to_string(2.6 * rows + 1.4) + "]}";
        return "[" + all + "]";
    }

    /// A scene of `robot` among the objects around (cx, cy), its goal 0.9 m south-east of them.
    inline std::string scene(const std::string &name, const std::string &robot, const std::string &workspace, double cx,
                             double cy)
    {
        return R"({"format": "kpmp-scene", "version": 1, "name": ")" + name + R"(", "workspace": )" + workspace +
               R"(, "robot": )" + robot + R"(, "movable": )" + objectsAround(cx, cy) + R"(, "goal": {"position": [)" +
               std::to_string(cx + 0.3) + ", " + std::to_string(cy - 0.9) + R"(], "tolerance": 0.2}})";
    }
}  // namespace clutter
