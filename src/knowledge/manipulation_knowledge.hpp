#pragma once
// Manipulation knowledge K_M (paper, section 3.2.2): inferred once from the
// semantic knowledge before planning and fixed while planning. It answers the
// paper's four predicates: object_classification, manipulatable_region,
// object_properties and robot_properties.
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kpmp/kpmp.h"
#include "scene/scene.hpp"

namespace kpmp
{
    /// A manipulation region (mRegion): the area, in the object's frame, the
    /// robot must be in to push the object through one face.
    struct MRegion
    {
        int face = 0;                ///< index of the face (edge) it lies against, or sector for circles
        Vec2 normal;                 ///< outward normal of that face: the robot pushes along -normal
        std::vector<Vec2> polygon;   ///< convex, counter-clockwise, object frame
        int opposite = -1;           ///< index of the region on the opposite face, -1 if none
        bool sector = false;         ///< a circle's sector (no straight face): polygon[0] is the centre
        /// The face's ends, object frame (polygon[0] and polygon[3] of a face region).
        Vec2 faceStart() const
        {
            return polygon[0];
        }
        Vec2 faceEnd() const
        {
            return polygon[3];
        }
    };

    struct ObjectKnowledge
    {
        std::string name;
        kpmp_object_class objectClass = KPMP_OBJECT_FREE;  ///< object_classification
        MotionAxis axis = MotionAxis::None;                ///< permitted axis of a co-mObject
        double mass = 0.0, groundFriction = 0.0;           ///< object_properties
        double pushForce = 0.0;                            ///< mu*m*g, N
        double width = 0.0, depth = 0.0;                   ///< bounding extents, m
        std::vector<MRegion> regions;                      ///< manipulatable_region (empty when fixed)

        bool manipulatable() const
        {
            return objectClass == KPMP_OBJECT_FREE || objectClass == KPMP_OBJECT_CONSTRAINED;
        }
    };

    struct RobotKnowledge  ///< robot_properties
    {
        double forceMin = 0.0, forceMax = 0.0;  ///< dynamic: free-space force range F
        double maxForce = 0.0;                  ///< dynamic: the robot's largest force
        double maxSpeed = 0.0;                  ///< dynamic: velocity bound
        double mass = 0.0, radius = 0.0;
    };

    struct ManipulationKnowledge
    {
        std::vector<ObjectKnowledge> objects;  ///< one per movable object, scene order
        RobotKnowledge robot;
        double alpha = 0.5;        ///< scale of F inside an mRegion
        ReasoningSettings settings;  ///< the scene's reasoning and steering settings
        double regionDepth = 0.0;  ///< how far an mRegion reaches out of its face, m
        std::string ontology;      ///< the file it was inferred from ("" when the scene gave everything)
    };

    /// Infers K_M from a complete, validated scene (its values already merged
    /// with the ontology's).
    /// `toolRadius` is the bounding radius of the robot's tool (disc, chassis, end effector).
    ManipulationKnowledge inferManipulationKnowledge(const Scene &scene, double toolRadius);

}  // namespace kpmp
