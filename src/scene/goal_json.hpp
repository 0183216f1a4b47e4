#pragma once
// A goal as a scene file's "goal" object states it (docs/scene-format.md): what
// the scene file writer and the geometry JSON both write.
#include <nlohmann/json_fwd.hpp>

#include "scene/scene.hpp"

namespace kpmp
{
    nlohmann::json goalJson(const Goal &goal);
}  // namespace kpmp
