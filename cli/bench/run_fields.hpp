#pragma once
// The one list of what a benchmark records of each run: every column of
// runs.csv, every key of runs.json and every per-run property of the OMPL
// logs comes from it, so a metric added to kpmp_metrics (or kpmp_robustness) is added here once.
#include <type_traits>
#include <variant>
#include <vector>

#include "bench_types.hpp"
#include "kpmp/kpmp.h"

namespace cli::bench
{
    struct RunField
    {
        /// The record a member pointer points into (const when the run is).
        template <typename Run, typename T>
        static auto &of(Run &r, T kpmp_metrics::*)
        {
            return r.m;
        }
        template <typename Run, typename T>
        static auto &of(Run &r, T kpmp_robustness::*)
        {
            return r.robustness;
        }

        const char *key;       ///< the field's name (kpmp_metrics', or robust_ and kpmp_robustness'): CSV column, runs.json key
        const char *omplName;  ///< the OMPL log property, with its SQL type
        std::variant<double kpmp_metrics::*, std::size_t kpmp_metrics::*, int kpmp_metrics::*,
                     double kpmp_robustness::*, std::size_t kpmp_robustness::*>
            member;

        double value(const RunResult &r) const
        {
            return std::visit([&](auto p) { return static_cast<double>(of(r, p).*p); }, member);
        }
        void set(RunResult &r, double v) const
        {
            std::visit(
                [&](auto p) {
                    auto &record = of(r, p);
                    record.*p = static_cast<std::remove_reference_t<decltype(record.*p)>>(v);
                },
                member);
        }
        bool isFlag() const
        {
            return std::holds_alternative<int kpmp_metrics::*>(member);
        }
    };

    const std::vector<RunField> &runFields();
}  // namespace cli::bench
