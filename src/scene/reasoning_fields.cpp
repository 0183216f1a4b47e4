#include "scene/reasoning_fields.hpp"

#include <cmath>

#include "scene/scene_parser.hpp"

namespace kpmp
{
    const std::vector<ReasoningField> &reasoningFields()
    {
        using RS = ReasoningSettings;
        static const std::vector<ReasoningField> fields = {
            {"alpha", "hasAlpha", 0.01, 0.99, &RS::alpha},
            {"region_depth", "hasRegionDepth", limits::kMinSize, limits::kMaxSize, &RS::regionDepth},
            {"steer_share", "hasSteerShare", 0.0, 0.95, &RS::steerShare},
            {"steer_cone", "hasSteerCone", 0.0, M_PI, &RS::steerCone},
            {"target_share", "hasTargetShare", 0.0, 1.0, &RS::targetShare},
            {"free_space_hold", "hasFreeSpaceHold", 1, 20, &RS::freeSpaceHold},
            {"vertex_pushes", "hasVertexPushes", 0, 1, &RS::vertexPushes},
            {"link_pushes", "hasLinkPushes", 0, 1, &RS::linkPushes},
            {"approach_only", "hasApproachOnly", 0, 1, &RS::approachOnly},
            {"tool_route", "hasToolRoute", 0, 1, &RS::toolRoute},
            {"drift_tolerance", "hasDriftTolerance", 1e-3, limits::kMaxSize, &RS::driftTolerance},
            {"rotation_tolerance", "hasRotationTolerance", 1e-3, M_PI, &RS::rotationTolerance},
        };
        return fields;
    }
}  // namespace kpmp
