#pragma once
// The one list of what a benchmark records of each run: every column of
// runs.csv, every key of runs.json and every per-run property of the OMPL
// logs comes from it, so a metric added to kpmp_metrics is added here once.
#include <variant>
#include <vector>

#include "kpmp/kpmp.h"

namespace cli::bench
{
    struct RunField
    {
        const char *key;       ///< the kpmp_metrics field's name: CSV column and runs.json key
        const char *omplName;  ///< the OMPL log property, with its SQL type
        std::variant<double kpmp_metrics::*, std::size_t kpmp_metrics::*, int kpmp_metrics::*> member;

        double value(const kpmp_metrics &m) const
        {
            return std::visit([&](auto p) { return static_cast<double>(m.*p); }, member);
        }
        void set(kpmp_metrics &m, double v) const
        {
            std::visit([&](auto p) { m.*p = static_cast<std::remove_reference_t<decltype(m.*p)>>(v); }, member);
        }
        bool isFlag() const
        {
            return std::holds_alternative<int kpmp_metrics::*>(member);
        }
    };

    const std::vector<RunField> &runFields();
}  // namespace cli::bench
