#pragma once
// The scene model: everything a planning problem is made of, validated and
// complete. Built by scene_parser from JSON, completed from the ontology by
// the knowledge loader, then never changed: planners share it read-only.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kpmp/kpmp.h"
#include "scene/uncertainty.hpp"

namespace kpmp
{
    /// Marks a value the scene file left for the ontology to give.
    constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
    inline bool isUnset(double v)
    {
        return v != v;
    }

    enum class ShapeType
    {
        Box,
        Circle,
        Polygon
    };

    struct Shape
    {
        ShapeType type = ShapeType::Box;
        double width = kUnset;   ///< box: extent along the body's x axis
        double depth = kUnset;   ///< box: extent along the body's y axis
        double radius = kUnset;  ///< circle
        std::vector<Vec2> vertices;  ///< polygon, counter-clockwise, body frame

        /// The outline as a convex polygon in the body frame (boxes and polygons).
        std::vector<Vec2> outline() const;
        /// Radius of the smallest circle about the body origin holding the shape.
        double boundingRadius() const;
        double area() const;
    };

    struct FixedObject
    {
        std::string name;
        Shape shape;
        Pose pose;
    };

    /// What the semantic knowledge declares an object to be (before inference).
    enum class DeclaredClass
    {
        Unset,
        Fixed,
        Free,
        Constrained
    };

    /// A co-mObject's permitted motion axis, in the object's own frame.
    enum class MotionAxis
    {
        None,
        X,
        Y
    };

    struct MovableObject
    {
        std::string name;
        Shape shape;
        Pose pose;
        Twist velocity;                  ///< at the start (a scene file's "velocity"; at rest by default)
        double mass = kUnset;            ///< kg
        double groundFriction = kUnset;  ///< mu against the floor
        double surfaceFriction = 0.5;    ///< Box2D fixture friction against other bodies
        DeclaredClass declared = DeclaredClass::Unset;
        MotionAxis axis = MotionAxis::None;
        /// How its mass, floor friction and start pose may differ in the world a plan meets.
        BodyUncertainty uncertainty;
    };

    struct RobotKind;  // src/robot/robot_kind.hpp: what a robot kind reads, checks and builds

    /// The parameters of one robot kind (a car's chassis, an arm's links),
    /// defined beside that kind's model in src/robot/.
    struct RobotSpec
    {
        virtual ~RobotSpec() = default;
    };

    /// What every robot has, and the parameters of its one kind.
    struct Robot
    {
        const RobotKind *kind = nullptr;  ///< set by the robot reader; never null in a parsed scene
        std::shared_ptr<const RobotSpec> spec;
        std::string name = "robot";
        double radius = kUnset;
        double mass = kUnset;
        double groundFriction = kUnset;
        double surfaceFriction = 0.5;
        double forceMin = kUnset;  ///< F = [forceMin, forceMax]: free-space range, N
        double forceMax = kUnset;
        double maxForce = kUnset;  ///< the robot's largest force, N
        double maxSpeed = kUnset;  ///< m/s; faster states are invalid
        /// Drive resistance proportional to speed (Box2D linear damping, 1/s):
        /// what a wheeled base loses in its motors and wheels, beyond floor friction.
        double linearDamping = kUnset;  ///< optional: 0 when neither scene nor ontology gives it
        Pose start;  ///< where the robot stands (an arm: its base; its links start at their start angles)
        Twist velocity;  ///< the tool's velocity at the start (disc, car chassis); an arm moves by its joints' rates
        /// The robot's joint coordinates at the start, one per joint its kind has
        /// (RobotModel::jointCount): an arm's link angles, a car's steering angle; and their rates.
        std::vector<double> joints, jointRates;
        /// How its mass, floor friction and start pose may differ ("uncertainty.robot").
        BodyUncertainty uncertainty;
        /// Does any body move at the start? (A moving start is not settled: loading/settle_start.hpp.)
        bool moving() const
        {
            for (double r : jointRates)
                if (r != 0.0)
                    return true;
            return !velocity.atRest();
        }
    };

    /// An object to be placed: its centre within `tolerance` of `position` (and its heading
    /// within `headingTolerance` of `heading`, when one is given), at rest.
    struct PlaceGoal
    {
        std::string object;
        int objectIndex = -1;
        Vec2 position;
        double tolerance = 0.0;
        double heading = kUnset;
        double headingTolerance = 0.3;
    };

    /// Below this speed a placed object is at rest, so its goal still holds after the plan ends, m/s.
    constexpr double kPlacedRestSpeed = 0.05;

    struct Goal
    {
        /// Optional: a movable object the goal is attached to (a grasp pose);
        /// position and heading are then in that object's frame, wherever it is.
        std::string object;
        int objectIndex = -1;
        Vec2 position;          ///< of the robot's tool: disc centre, chassis centre, end effector
        double tolerance = 0.0;
        double heading = kUnset;  ///< optional: the tool's heading must be within headingTolerance
        double headingTolerance = 0.3;
        /// Is there a goal for the tool? A scene may give only object goals (`place`).
        bool forTool = true;
        /// Objects to put where they belong ("goal.place"); the goal holds when every one is placed
        /// (and the tool is at its goal, when there is one).
        std::vector<PlaceGoal> place;
        /// How many of `place`, the first listed, the goal holds for: all unless a search places
        /// them in stages (place_stages), whose stage k holds for the first k. The knowledge sees
        /// every entry in every stage, so a stage steers and judges a push as the whole scene does
        /// and the joined path replays in the scene as the stages planned it.
        std::size_t placeRequired = std::numeric_limits<std::size_t>::max();
        /// The entries of `place` the goal holds for.
        std::size_t requiredPlaces() const
        {
            return std::min(placeRequired, place.size());
        }
    };

    struct Workspace
    {
        Vec2 min, max;
        bool contains(Vec2 p) const
        {
            return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
        }
    };

    struct Physics
    {
        double timeStep = 1.0 / 60.0;
        int velocityIterations = 8;
        int positionIterations = 3;
        int stepsPerPropagation = 6;  ///< Box2D steps in one OMPL propagation step
        double gravity = 9.81;        ///< for mu*m*g; the world itself is top-down (no gravity)
        double contactTolerance = 0.01;  ///< gap below which two bodies touch, m
        double maxLinearSpeed = 10.0;    ///< state-space bound for objects, m/s
        double maxAngularSpeed = 20.0;   ///< rad/s
        /// Build and step only the bodies a propagation can touch (world/reach.hpp); off: all of them.
        bool culling = true;

        double propagationStep() const
        {
            return timeStep * stepsPerPropagation;
        }
    };

    struct PlannerDefaults
    {
        std::string planner = "kpiece";
        kpmp_mode mode = KPMP_MODE_KAPPA;
        std::uint32_t seed = 1;
        double timeLimit = 30.0;
        int minControlSteps = 1;
        int maxControlSteps = 10;
        /// The plain-narrow baseline's range reaches (1 + narrowMargin) times the
        /// heaviest pushable object's mu*m*g: the force above friction that
        /// accelerates the robot and the object (docs/metrics.md, "Baselines").
        double narrowMargin = 0.25;
        /// The planner parameters the scene sets (goal_bias, grid_cells, ...),
        /// checked against the planner table when the scene is loaded.
        std::map<std::string, double> parameters;
    };

    /// Tunables of the reasoning process (paper, section 4.2) and of the
    /// control sampling the knowledge steers (docs/scene-format.md).
    struct ReasoningSettings
    {
        double alpha = 0.5;         ///< F is scaled by alpha inside an mRegion (alpha < 1)
        double regionDepth = kUnset;  ///< how far an mRegion reaches out of its face; default: robot diameter
        /// Share of the sampled controls that head somewhere useful (the goal, an
        /// active mRegion of an object in the way, into an object along its
        /// region's push direction); the rest stay uniform.
        double steerShare = 0.7;  // chosen by measurement: bench/README.md, "Steering defaults"
        double steerCone = 0.6;  ///< rad: half-angle of the cone around a directed control's heading
        /// Share of the remaining (undirected) controls that head for the target
        /// state a planner gives (RRT, EST, PDST, SyclopRRT: sampleTo); the rest
        /// of them stay uniform. Half, chosen before measuring: bench/README.md.
        double targetShare = 0.5;
        /// A propagation step in free space simulates this many times the scene's
        /// steps_per_propagation: controls are held long in free space, short near objects.
        int freeSpaceHold = 3;  // chosen by measurement, as steerShare
        /// Chain pushes: a region occupied by a movable neighbour that can itself be
        /// pushed stays active, and so does its opposite, with the neighbour's
        /// mu*m*g added to the contact range. Off: the paper's rule exactly.
        bool chainPushes = true;
        /// Vertex pushes: a touch at an object's corner, which counts for no face's mRegion, is
        /// admitted when the push is stable (the line from the contact to the centre of mass lies
        /// inside the contact's friction cone) and nothing stands close ahead of the object
        /// (docs/scene-format.md). 1 on, 0 off; never under the paper rule (chainPushes off).
        int vertexPushes = 1;
        /// Link pushes: a robot body other than the tool (an arm's link) may push an object where
        /// the tool's touch would count (a face of an active mRegion, or a stable corner push),
        /// judged on that body's own contact (docs/scene-format.md). 1 on, 0 off (only the tool
        /// may touch an object); never under the paper rule, whose regions are for the tool.
        int linkPushes = 1;
        /// Approach only: the tool is near an mRegion (C_int: αF, short steps) while it stands in
        /// it and closes on its face (still, or moving into it within 30° of its inward normal),
        /// not while it passes or leaves it (docs/scene-format.md). 1 on, 0 off (the paper's
        /// C_int, wherever it stands in the region), unset (-1): on for the disc and the car, off
        /// for the arm (RobotKind::approachOnly); never under the paper rule.
        int approachOnly = -1;
        /// The tool's route: free-space steering heads along the tool's way to its goal round the
        /// objects where there is room (Routes), and an object near the tool that the route does
        /// not lead into is left rather than pushed (docs/scene-format.md). 1 on, 0 off, unset
        /// (-1): on for a tool that turns on the spot (the disc), off for the car and the arm;
        /// never under the paper rule.
        int toolRoute = -1;
        double driftTolerance = 0.05;     ///< m: a constrained object's sideways drift off its axis
        double rotationTolerance = 0.15;  ///< rad: a constrained object's rotation

        /// What a kappa control's selector (its last dimension, uniform in
        /// [0, 1)) asks for: below steerShare the knowledge aims it (Problem::decide),
        /// in the next targetShare of the rest it heads for the planner's target
        /// state (TargetAimedControlSampler), above that it stays as sampled.
        enum class Selector
        {
            Knowledge,
            Target,
            Uniform
        };
        /// The share of controls neither directed nor target-aimed, (1 - steerShare) (1 - targetShare).
        double uniformShare() const
        {
            return (1.0 - steerShare) * (1.0 - targetShare);
        }
        Selector selectorBand(double selector) const
        {
            if (selector < steerShare)
                return Selector::Knowledge;
            return selector < steerShare + targetShare * (1.0 - steerShare) ? Selector::Target : Selector::Uniform;
        }
    };

    /// The least share of uniform controls a scene may leave (docs/scene-format.md).
    constexpr double kMinUniformShare = 0.05;

    struct Scene
    {
        int version = 1;
        std::string name;
        std::string ontologyPath;  ///< absolute or relative to the working directory; empty: none
        Workspace workspace;
        Physics physics;
        std::vector<FixedObject> fixed;
        std::vector<MovableObject> movable;
        Robot robot;
        Goal goal;
        PlannerDefaults planner;
        ReasoningSettings reasoning;
        std::set<std::string> reasoningGiven;  ///< the "reasoning" keys the scene file gives
        /// Where the ontology gave a value the scene file does not (scene path, such as
        /// "movable[1].mass", to "ontology file 'x.ttl' line 12: individual 'box' property
        /// kp:hasMass"), so a check of that value can name its source.
        std::map<std::string, std::string> ontologySources;
        /// The objects' spreads the scene-wide "uncertainty.objects" gave ("movable[1].uncertainty.mass"):
        /// an object's own, in the scene or its ontology, comes before them.
        std::set<std::string> sharedSpreads;

        /// Does the scene state any uncertainty (docs/scene-format.md, "Uncertainty")?
        bool uncertain() const
        {
            if (robot.uncertainty.any())
                return true;
            for (const MovableObject &m : movable)
                if (m.uncertainty.any())
                    return true;
            return false;
        }
    };
}  // namespace kpmp
