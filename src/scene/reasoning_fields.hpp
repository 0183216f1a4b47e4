#pragma once
// The reasoning settings a scene's "reasoning" object and its ontology's
// kp:ReasoningSettings individual may give: one list, read by the scene
// parser and by the ontology merge, so a key, its ontology property and its
// range are written once (docs/scene-format.md, docs/ontology.md).
#include <variant>
#include <vector>

#include "scene/scene.hpp"

namespace kpmp
{
    struct ReasoningField
    {
        const char *key;       ///< in the scene's "reasoning" object
        const char *property;  ///< the kp: data property of a kp:ReasoningSettings individual
        double min, max;       ///< the accepted range
        std::variant<double ReasoningSettings::*, int ReasoningSettings::*> member;

        bool integer() const
        {
            return std::holds_alternative<int ReasoningSettings::*>(member);
        }
        double get(const ReasoningSettings &s) const
        {
            return std::visit([&](auto p) { return static_cast<double>(s.*p); }, member);
        }
        void set(ReasoningSettings &s, double v) const
        {
            std::visit([&](auto p) { s.*p = static_cast<std::remove_reference_t<decltype(s.*p)>>(v); }, member);
        }
    };

    /// The numeric settings.
    const std::vector<ReasoningField> &reasoningFields();

    /// The one setting that is a name: the occupancy rule, "chain" or "paper".
    struct ReasoningRuleField
    {
        static constexpr const char *key = "rule";
        static constexpr const char *property = "hasReasoningRule";
        static bool chainPushes(const std::string &name)
        {
            return name == "chain";
        }
    };
}  // namespace kpmp
