#include "loading/settle_start.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "world/physics_world.hpp"

namespace kpmp
{
    namespace
    {
        /// Below this an object's move is Box2D's float rounding of the file's pose, m.
        constexpr double kRounding = 1e-6;

        /// `seconds` of full physics from `w` with the robot's actuators off.
        WorldState simulate(const Scene &scene, const SceneGeometry &geometry, const WorldState &w, double seconds)
        {
            const RobotModel &robot = geometry.robot();
            double u[kMaxControlDimension] = {};
            const Actuation off = robot.actuation(w, ControlRange{0.0, 0.0}, u);
            PhysicsWorld world(scene, geometry, w);
            world.run(off, static_cast<int>(std::lround(seconds / scene.physics.timeStep)));
            WorldState out;
            world.read(out);
            return out;
        }

        /// The farthest any point of an object moved between two states, and which object: its
        /// origin's move and its turn times its bounding radius (a resting pair that only turns
        /// is not at rest).
        std::pair<double, int> farthest(const SceneGeometry &geometry, const WorldState &a, const WorldState &b)
        {
            std::pair<double, int> worst{0.0, -1};
            for (std::size_t i = 0; i < a.objectCount(); ++i)
            {
                const Pose &p = a.object(i).pose, &q = b.object(i).pose;
                const double d = std::hypot(p.x - q.x, p.y - q.y) +
                                 geometry.movableRadius(i) * std::fabs(std::remainder(p.theta - q.theta, 2.0 * M_PI));
                if (d > worst.first)
                    worst = {d, static_cast<int>(i)};
            }
            return worst;
        }

        /// Read-backs of a body at rest until its pose stays (a heading whose float lies past ±π
        /// wraps and rounds again; an origin recomputed from an off-origin centre of mass may
        /// round once more): where Box2D's own steps leave it. 8 passes are far more than seen.
        constexpr int kGridPasses = 8;

        /// Puts each object at rest where Box2D holds a body at rest there (outOfReach: its float
        /// transform, its origin recomputed from its centre of mass, as after every step, read
        /// back until it stays). A file's decimal poses mostly lie between floats; left there,
        /// the first step that leaves an object out reads it back a little off its scene pose,
        /// and from then on every tree state holds every object off its pose, so that each
        /// propagation looked at every object (world/rest_index.hpp). Box2D's input does not
        /// change where the centre of mass is the body's origin and the heading's float lies
        /// within ±π: it builds the same float transform.
        void onFloatGrid(Scene &scene, SceneGeometry &geometry)
        {
            bool moved = false;
            for (std::size_t i = 0; i < scene.movable.size(); ++i)
            {
                if (!scene.movable[i].velocity.atRest())
                    continue;  // a moving object leaves its pose at the first step anyway
                Pose &pose = scene.movable[i].pose;
                for (int pass = 0; pass < kGridPasses && !heldAsIs(pose, geometry.movableCentre(i), &pose); ++pass)
                    moved = true;
            }
            if (moved)
                geometry.restAt(scene);
        }
    }  // namespace

    bool startsMoving(const Scene &scene)
    {
        if (scene.robot.moving())
            return true;
        for (const MovableObject &m : scene.movable)
            if (!m.velocity.atRest())
                return true;
        return false;
    }

    double restlessness(const Scene &scene, const SceneGeometry &geometry, double seconds)
    {
        const WorldState start = startWorldState(scene, geometry.robot());
        return farthest(geometry, start, simulate(scene, geometry, start, seconds)).first;
    }

    SettleReport settleStart(Scene &scene, SceneGeometry &geometry)
    {
        SettleReport report;
        if (scene.movable.empty())
            return report;
        if (startsMoving(scene))
        {
            onFloatGrid(scene, geometry);  // a start in motion is taken as it is given, on Box2D's floats
            return report;
        }
        const WorldState start = startWorldState(scene, geometry.robot());
        WorldState w = start;
        for (int second = 0; second < kSettleSeconds; ++second)
        {
            WorldState next = simulate(scene, geometry, w, 1.0);
            const auto [moved, object] = farthest(geometry, w, next);
            if (second == 0 && moved <= kRounding)
            {
                // At rest as the file gives it: the file's poses stay, as Box2D holds them.
                onFloatGrid(scene, geometry);
                return report;
            }
            // The robot is held where it starts, every object at rest where it got to.
            for (std::size_t b = 0; b < start.robotBodies; ++b)
                next.bodies[b] = start.bodies[b];
            for (std::size_t i = 0; i < next.objectCount(); ++i)
                next.object(i).vx = next.object(i).vy = next.object(i).w = 0.0;
            w = next;
            if (moved <= kSettledMove)
            {
                for (std::size_t i = 0; i < scene.movable.size(); ++i)
                    scene.movable[i].pose = w.object(i).pose;
                geometry.restAt(scene);
                const auto [largest, which] = farthest(geometry, start, w);
                report.largestMove = largest;
                report.object = which;
                return report;
            }
            report.object = object;
        }
        const std::size_t i = static_cast<std::size_t>(std::max(report.object, 0));
        throw sceneError("movable[" + std::to_string(i) + "].pose",
                         "'" + scene.movable[i].name + "' does not come to rest within " +
                             std::to_string(kSettleSeconds) + " s of physics from where the scene puts it");
    }
}  // namespace kpmp
