#pragma once
// What every C ABI source file shares: the handles' definitions, and guard(),
// which turns each exception into a status code and the thread's last-error
// message, so nothing thrown inside crosses the boundary.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <string>

#include <ompl/util/Console.h>

#include "execution/closed_loop.hpp"
#include "loading/live_state.hpp"
#include "loading/loaded_scene.hpp"
#include "session/planner_session.hpp"
#include "session/sliced_query.hpp"
#include "core/error.hpp"
#include "kpmp/kpmp.h"

struct kpmp_scene
{
    std::shared_ptr<const kpmp::LoadedScene> rep;
};

struct kpmp_planner
{
    std::unique_ptr<kpmp::PlannerSession> session;
};

struct kpmp_solution
{
    kpmp_solution(std::shared_ptr<const kpmp::Solution> s, std::shared_ptr<const kpmp::LoadedScene> planned)
      : shared(std::move(s)), rep(*shared), scene(std::move(planned))
    {
    }
    /// Immutable, so shared: a query's best path so far is handed out without a copy.
    std::shared_ptr<const kpmp::Solution> shared;
    const kpmp::Solution &rep;
    std::shared_ptr<const kpmp::LoadedScene> scene;  ///< the scene it was planned on
};

struct kpmp_state
{
    kpmp::LiveState rep;
    std::shared_ptr<const kpmp::LoadedScene> from;  ///< the scene it was taken from: its goal is the default
};

struct kpmp_executor
{
    std::unique_ptr<kpmp::ClosedLoop> rep;
};

struct kpmp_query
{
    std::unique_ptr<kpmp::SlicedQuery> rep;
    std::shared_ptr<const kpmp::LoadedScene> scene;
};

namespace kpmp_capi
{
    /// The calling thread's last error message (kpmp_last_error).
    std::string &lastError();

    inline void setError(const std::string &message)
    {
        lastError() = message;
    }

    template <typename F>
    kpmp_status guard(F &&body) noexcept
    {
        try
        {
            lastError().clear();
            body();
            return KPMP_OK;
        }
        catch (const kpmp::Error &e)
        {
            setError(e.what());
            return e.status();
        }
        catch (const std::bad_alloc &)
        {
            setError("out of memory");
            return KPMP_E_NO_MEMORY;
        }
        catch (const std::exception &e)
        {
            setError(std::string("internal error: ") + e.what());
            return KPMP_E_INTERNAL;
        }
        catch (...)
        {
            setError("internal error: unknown exception");
            return KPMP_E_INTERNAL;
        }
    }

    inline void require(const void *p, const char *name)
    {
        if (!p)
            throw kpmp::Error(KPMP_E_INVALID_ARGUMENT, std::string(name) + ": must not be NULL");
    }

    /// The sizes of every released layout of a struct, oldest first. Fields are
    /// only added at the end, so an older layout is a prefix of today's.
    template <typename T>
    struct Layouts
    {
        static constexpr std::size_t sizes[] = {sizeof(T)};
    };
    template <>
    struct Layouts<kpmp_metrics>
    {
        static constexpr std::size_t sizes[] = {offsetof(kpmp_metrics, propagations_move),  // 0.1
                                                offsetof(kpmp_metrics, mean_power_w),       // 0.2
                                                offsetof(kpmp_metrics, objects_to_place),   // 0.3, 0.4
                                                offsetof(kpmp_metrics, tree_bytes),         // 0.5
                                                sizeof(kpmp_metrics)};
    };
    template <>
    struct Layouts<kpmp_object_info>
    {
        static constexpr std::size_t sizes[] = {offsetof(kpmp_object_info, present),  // 0.1 to 0.5
                                                sizeof(kpmp_object_info)};
    };
    template <>
    struct Layouts<kpmp_planner_def>
    {
        static constexpr std::size_t sizes[] = {offsetof(kpmp_planner_def, max_propagations),  // 0.1
                                                offsetof(kpmp_planner_def, shortcut_cost),     // 0.2 (its sizeof:
                                                // threads and tail padding)
                                                sizeof(kpmp_planner_def)};
    };

    template <typename T>
    void requireLayout(std::size_t size, const char *name)
    {
        std::string known;
        for (std::size_t s : Layouts<T>::sizes)
        {
            if (s == size)
                return;
            known += (known.empty() ? "" : ", ") + std::to_string(s);
        }
        throw kpmp::Error(KPMP_E_STRUCT_SIZE, std::string(name) + "->struct_size: " + std::to_string(size) +
                                                  " is not the size of any layout of " + name + " (" + known +
                                                  "; this header's is " + std::to_string(sizeof(T)) + ")");
    }

    /// A caller's definition of any released layout, widened to today's: the
    /// fields its layout lacks take their defaults.
    kpmp_planner_def readDefinition(const kpmp_planner_def *def);

    /// Fills a result struct of any released layout: `fill` writes today's
    /// layout, and only the bytes the caller's layout has are copied out.
    template <typename T, typename F>
    void writeResult(T *out, const char *name, F &&fill)
    {
        require(out, name);
        const std::size_t size = out->struct_size;
        requireLayout<T>(size, name);
        T full{};
        fill(full);
        full.struct_size = size;
        std::memcpy(static_cast<void *>(out), &full, size);
    }

    inline char *copyString(const std::string &s)
    {
        char *out = static_cast<char *>(std::malloc(s.size() + 1));
        if (!out)
            throw std::bad_alloc();
        std::memcpy(out, s.c_str(), s.size() + 1);
        return out;
    }

    inline const kpmp::WorldState &stateAt(const kpmp_solution *s, std::size_t index)
    {
        if (index >= s->rep.states.size())
            throw kpmp::Error(KPMP_E_INDEX, "state_index: " + std::to_string(index) + " is past the last state (" +
                                                std::to_string(s->rep.states.size()) + " states)");
        return s->rep.states[index];
    }

    /// A solution handle for the caller, holding the scene it was planned on.
    inline kpmp_solution *newSolution(std::shared_ptr<const kpmp::Solution> rep,
                                      std::shared_ptr<const kpmp::LoadedScene> scene)
    {
        return new kpmp_solution(std::move(rep), std::move(scene));
    }
    inline kpmp_solution *newSolution(kpmp::Solution rep, std::shared_ptr<const kpmp::LoadedScene> scene)
    {
        return newSolution(std::make_shared<const kpmp::Solution>(std::move(rep)), std::move(scene));
    }

    inline kpmp_pose toPose(const kpmp::Pose &p)
    {
        return {p.x, p.y, p.theta};
    }

    /// OMPL's informational chatter and its warnings (such as the goal samples
    /// SyCLoP skips, which kpmp expects) would go to the host's stderr: keep errors.
    inline void quietOmpl()
    {
        static std::once_flag once;
        std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); });
    }
}  // namespace kpmp_capi
