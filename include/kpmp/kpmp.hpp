// kpmp for C++17: a header-only layer over the C ABI (kpmp.h). RAII handles,
// exceptions that carry the status and the library's message, vectors of poses.
// It adds no symbol to libkpmp: everything here is inline over the C functions.
#ifndef KPMP_KPMP_HPP
#define KPMP_KPMP_HPP

#include <atomic>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kpmp/kpmp.h"

namespace kpmp
{
    /// A failed call: status() is the kpmp_status, what() the library's message.
    class Error : public std::runtime_error
    {
    public:
        Error(kpmp_status status, const std::string &message)
          : std::runtime_error(std::string(kpmp_status_name(status)) + ": " + message), status_(status)
        {
        }
        kpmp_status status() const noexcept
        {
            return status_;
        }

    private:
        kpmp_status status_;
    };

    namespace detail
    {
        inline void check(kpmp_status status)
        {
            if (status != KPMP_OK)
                throw Error(status, kpmp_last_error());
        }
        inline std::string take(char *text)
        {
            std::string s = text ? text : "";
            kpmp_string_free(text);
            return s;
        }
        template <typename T, void (*Destroy)(T *)>
        struct Deleter
        {
            void operator()(T *p) const noexcept
            {
                Destroy(p);
            }
        };
    }  // namespace detail

    using Pose = kpmp_pose;

    /// A loaded, validated scene; immutable, shareable by threads and planners.
    class Scene
    {
    public:
        static Scene load(const std::string &path)
        {
            kpmp_scene *s = nullptr;
            detail::check(kpmp_scene_load_file(&s, path.c_str()));
            return Scene(s);
        }
        static Scene fromString(const std::string &json, const std::string &baseDir = ".")
        {
            kpmp_scene *s = nullptr;
            detail::check(kpmp_scene_load_string(&s, json.data(), json.size(), baseDir.c_str()));
            return Scene(s);
        }
        std::string name() const
        {
            return kpmp_scene_name(handle_.get());
        }
        std::size_t objectCount() const
        {
            return kpmp_scene_object_count(handle_.get());
        }
        std::string knowledgeJson() const
        {
            char *text = nullptr;
            detail::check(kpmp_scene_knowledge_json(handle_.get(), &text));
            return detail::take(text);
        }
        const kpmp_scene *get() const noexcept
        {
            return handle_.get();
        }

    private:
        explicit Scene(kpmp_scene *s) : handle_(s, kpmp_scene_destroy)
        {
        }
        std::shared_ptr<kpmp_scene> handle_;  // shared: planners keep their scene alive
    };

    /// A planning result: metrics, the replayed path, JSON.
    class Solution
    {
    public:
        const kpmp_metrics &metrics() const noexcept
        {
            return metrics_;
        }
        bool solved() const noexcept
        {
            return metrics_.solved != 0;
        }
        std::uint32_t seed() const
        {
            return kpmp_solution_seed(handle_.get());
        }
        /// The robot's tool at each of the path's steps + 1 states.
        std::vector<Pose> robotPoses() const
        {
            std::vector<Pose> out(metrics_.path_steps + 1);
            for (std::size_t i = 0; i < out.size(); ++i)
                detail::check(kpmp_solution_robot_pose(handle_.get(), i, &out[i]));
            return out;
        }
        std::vector<Pose> objectPoses(std::size_t object) const
        {
            std::vector<Pose> out(metrics_.path_steps + 1);
            for (std::size_t i = 0; i < out.size(); ++i)
                detail::check(kpmp_solution_object_pose(handle_.get(), i, object, &out[i]));
            return out;
        }
        std::string json(int include = KPMP_JSON_PATH) const
        {
            char *text = nullptr;
            detail::check(kpmp_solution_json(handle_.get(), include, &text));
            return detail::take(text);
        }

    private:
        friend class Planner;
        explicit Solution(kpmp_solution *s) : handle_(s)
        {
            metrics_.struct_size = sizeof metrics_;
            detail::check(kpmp_solution_metrics(handle_.get(), &metrics_));
        }
        std::unique_ptr<kpmp_solution, detail::Deleter<kpmp_solution, kpmp_solution_destroy>> handle_;
        kpmp_metrics metrics_{};
    };

    /// A planner over a scene (kept alive by the planner). One thread at a
    /// time; cancel() from any thread.
    class Planner
    {
    public:
        /// Defaults: the scene's. Change `definition()` fields before solve().
        explicit Planner(Scene scene, const std::string &name = "", kpmp_mode mode = KPMP_MODE_SCENE_DEFAULT,
                         std::uint32_t seed = 0)
          : scene_(std::move(scene)), name_(name)
        {
            kpmp_planner_def_default(&def_);
            def_.mode = mode;
            def_.seed = seed;
        }
        kpmp_planner_def &definition() noexcept
        {
            return def_;
        }
        /// A planner parameter by key (kpmp planners lists them).
        Planner &param(const std::string &key, double value)
        {
            params_.emplace_back(key, value);
            return *this;
        }
        Solution solve()
        {
            def_.planner = name_.empty() ? nullptr : name_.c_str();
            kpmp_planner *p = nullptr;
            detail::check(kpmp_planner_create(&p, scene_.get(), &def_));
            planner_.reset(p);
            running_.store(p);
            struct Done
            {
                std::atomic<kpmp_planner *> &running;
                ~Done()
                {
                    running.store(nullptr);
                }
            } done{running_};
            for (const auto &[key, value] : params_)
                detail::check(kpmp_planner_set_param(p, key.c_str(), value));
            kpmp_solution *s = nullptr;
            detail::check(kpmp_planner_solve(p, &s));
            return Solution(s);
        }
        /// Stops a running solve() soon; safe from any thread (a no-op between solves).
        void cancel() noexcept
        {
            if (kpmp_planner *p = running_.load())
                kpmp_planner_cancel(p);
        }

    private:
        Scene scene_;
        std::string name_;
        kpmp_planner_def def_{};
        std::vector<std::pair<std::string, double>> params_;
        std::unique_ptr<kpmp_planner, detail::Deleter<kpmp_planner, kpmp_planner_destroy>> planner_;
        std::atomic<kpmp_planner *> running_{nullptr};
    };
}  // namespace kpmp

#endif  // KPMP_KPMP_HPP
