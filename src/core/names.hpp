#pragma once
// The one place where the C ABI's enums get their names: the JSON documents,
// the command line and the bindings (through kpmp_*_name) all say these.
#include "kpmp/kpmp.h"

namespace kpmp
{
    inline const char *objectClassName(int c)
    {
        switch (c)
        {
            case KPMP_OBJECT_FIXED:
                return "fixed";
            case KPMP_OBJECT_FREE:
                return "free";
            case KPMP_OBJECT_CONSTRAINED:
                return "constrained";
            case KPMP_OBJECT_TOO_HEAVY:
                return "too_heavy";
        }
        return "unknown";
    }

    inline const char *locationName(int l)
    {
        switch (l)
        {
            case KPMP_LOCATION_MOVE:
                return "move";
            case KPMP_LOCATION_INTERACTION:
                return "interaction";
            case KPMP_LOCATION_CONTACT:
                return "contact";
            case KPMP_LOCATION_PLAIN:
                return "plain";
        }
        return "unknown";
    }

    inline const char *modeName(int m)
    {
        switch (m)
        {
            case KPMP_MODE_SCENE_DEFAULT:
                return "scene";
            case KPMP_MODE_KAPPA:
                return "kappa";
            case KPMP_MODE_PLAIN:
                return "plain";
            case KPMP_MODE_PLAIN_NARROW:
                return "plain-narrow";
            case KPMP_MODE_KAPPA_FIRST:
                return "kappa-first";
        }
        return "unknown";
    }

    inline const char *shortcutCostName(int c)
    {
        switch (c)
        {
            case KPMP_SHORTCUT_DURATION:
                return "duration";
            case KPMP_SHORTCUT_POWER:
                return "power";
            case KPMP_SHORTCUT_BALANCED:
                return "balanced";
        }
        return "unknown";
    }

    /// Every mode a scene or a caller may name, KPMP_MODE_SCENE_DEFAULT first.
    constexpr kpmp_mode kModes[] = {KPMP_MODE_SCENE_DEFAULT, KPMP_MODE_KAPPA, KPMP_MODE_PLAIN,
                                    KPMP_MODE_PLAIN_NARROW, KPMP_MODE_KAPPA_FIRST};

    /// A mode of rules a path can be judged by (kappa, plain, plain-narrow), not a search of
    /// several (kappa-first) or the scene's.
    constexpr bool isRulesMode(int m)
    {
        return m == KPMP_MODE_KAPPA || m == KPMP_MODE_PLAIN || m == KPMP_MODE_PLAIN_NARROW;
    }
}  // namespace kpmp
