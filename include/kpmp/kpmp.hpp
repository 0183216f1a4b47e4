// kpmp for C++17: a header-only layer over the C ABI (kpmp.h). RAII handles,
// exceptions that carry the status and the library's message, vectors of poses.
// It adds no symbol to libkpmp: everything here is inline over the C functions.
#ifndef KPMP_KPMP_HPP
#define KPMP_KPMP_HPP

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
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
    using Twist = kpmp_twist;

    inline std::string version()
    {
        return kpmp_version_string();
    }
    inline int versionNumber()
    {
        return kpmp_version_number();
    }
    inline int abiVersion()
    {
        return kpmp_abi_version();
    }
    /// The names every kpmp document uses ("free", "contact", "kappa", "duration", ...).
    inline std::string objectClassName(int c)
    {
        return kpmp_object_class_name(c);
    }
    inline std::string locationName(int l)
    {
        return kpmp_location_name(l);
    }
    inline std::string modeName(int m)
    {
        return kpmp_mode_name(m);
    }
    inline std::string shortcutCostName(int c)
    {
        return kpmp_shortcut_cost_name(c);
    }
    inline kpmp_mode modeFromName(const std::string &name)
    {
        kpmp_mode m = KPMP_MODE_SCENE_DEFAULT;
        detail::check(kpmp_mode_from_name(name.c_str(), &m));
        return m;
    }
    /// Every planner and its parameters (JSON).
    inline std::string plannersJson()
    {
        char *text = nullptr;
        detail::check(kpmp_planners_json(&text));
        return detail::take(text);
    }

    /// A goal for the tool, as a scene file's "goal" states it; `object` empty: in the world.
    struct Goal
    {
        double x = 0.0, y = 0.0, tolerance = 0.1;
        bool hasHeading = false;
        double heading = 0.0, headingTolerance = 0.3;
        std::string object;

        kpmp_goal c() const
        {
            kpmp_goal g{};
            g.struct_size = sizeof g;
            g.x = x;
            g.y = y;
            g.tolerance = tolerance;
            g.has_heading = hasHeading ? 1 : 0;
            g.heading = heading;
            g.heading_tolerance = headingTolerance;
            g.object = object.empty() ? nullptr : object.c_str();
            return g;
        }
    };

    /// An object to put in its place (kpmp.h, kpmp_place).
    struct Place
    {
        std::string object;
        double x = 0.0, y = 0.0, tolerance = 0.1;
        bool hasHeading = false;
        double heading = 0.0, headingTolerance = 0.3;

        kpmp_place c() const
        {
            kpmp_place p{};
            p.struct_size = sizeof p;
            p.object = object.c_str();
            p.x = x;
            p.y = y;
            p.tolerance = tolerance;
            p.has_heading = hasHeading ? 1 : 0;
            p.heading = heading;
            p.heading_tolerance = headingTolerance;
            return p;
        }
    };

    class Scene;
    class Solution;

    /// A moment of a scene's world as a value to edit (kpmp.h, kpmp_state); copyable.
    class State
    {
    public:
        State(const State &other) : handle_(nullptr, kpmp_state_destroy)
        {
            kpmp_state *s = nullptr;
            detail::check(kpmp_state_copy(other.get(), &s));
            handle_.reset(s);
        }
        State &operator=(const State &other)
        {
            if (this != &other)
                *this = State(other);
            return *this;
        }
        State(State &&) noexcept = default;
        State &operator=(State &&) noexcept = default;

        std::size_t objectCount() const
        {
            return kpmp_state_object_count(get());
        }
        std::size_t jointCount() const
        {
            return kpmp_state_joint_count(get());
        }
        std::pair<Pose, Twist> robot() const
        {
            Pose p{};
            Twist v{};
            detail::check(kpmp_state_robot(get(), &p, &v));
            return {p, v};
        }
        State &setRobot(const Pose &pose, const Twist &velocity = Twist{})
        {
            detail::check(kpmp_state_set_robot(get(), &pose, &velocity));
            return *this;
        }
        /// Joint angles and rates.
        std::pair<std::vector<double>, std::vector<double>> joints() const
        {
            std::size_t n = 0;
            detail::check(kpmp_state_joints(get(), nullptr, nullptr, 0, &n));
            std::vector<double> q(n), dq(n);
            detail::check(kpmp_state_joints(get(), q.data(), dq.data(), n, &n));
            return {q, dq};
        }
        State &setJoints(const std::vector<double> &angles, const std::vector<double> &rates = {})
        {
            if (!rates.empty() && rates.size() != angles.size())
                throw Error(KPMP_E_INVALID_ARGUMENT, "rates: one per joint, or none");
            detail::check(kpmp_state_set_joints(get(), angles.data(), rates.empty() ? nullptr : rates.data(),
                                                angles.size()));
            return *this;
        }
        struct Object
        {
            Pose pose;
            Twist velocity;
            bool present;
        };
        Object object(std::size_t index) const
        {
            Object o{};
            int present = 0;
            detail::check(kpmp_state_object(get(), index, &o.pose, &o.velocity, &present));
            o.present = present != 0;
            return o;
        }
        State &setObject(std::size_t index, const Pose &pose, const Twist &velocity = Twist{})
        {
            detail::check(kpmp_state_set_object(get(), index, &pose, &velocity));
            return *this;
        }
        State &setPresent(std::size_t index, bool present)
        {
            detail::check(kpmp_state_set_present(get(), index, present ? 1 : 0));
            return *this;
        }
        /// Throws naming the scene file's field a state (with `goal`; none: the scene's) could not have.
        void validate() const
        {
            detail::check(kpmp_state_validate(get(), nullptr));
        }
        void validate(const Goal &goal) const
        {
            const kpmp_goal g = goal.c();
            detail::check(kpmp_state_validate(get(), &g));
        }
        kpmp_state *get() const noexcept
        {
            return handle_.get();
        }

    private:
        friend class Scene;
        friend class Solution;
        explicit State(kpmp_state *s) : handle_(s, kpmp_state_destroy)
        {
        }
        std::unique_ptr<kpmp_state, void (*)(kpmp_state *)> handle_;
    };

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
        kpmp_object_info object(std::size_t index) const
        {
            kpmp_object_info info{};
            info.struct_size = sizeof info;
            detail::check(kpmp_scene_object(handle_.get(), index, &info));
            return info;
        }
        std::string knowledgeJson() const
        {
            char *text = nullptr;
            detail::check(kpmp_scene_knowledge_json(handle_.get(), &text));
            return detail::take(text);
        }
        std::string geometryJson() const
        {
            char *text = nullptr;
            detail::check(kpmp_scene_geometry_json(handle_.get(), &text));
            return detail::take(text);
        }
        /// A result's controls re-simulated here in full worlds: the report (JSON).
        std::string replay(const std::string &resultJson) const
        {
            char *text = nullptr;
            detail::check(kpmp_replay_json(handle_.get(), resultJson.data(), resultJson.size(), &text));
            return detail::take(text);
        }
        /// A result's forces and torques played in `samples` worlds drawn from this scene's
        /// uncertainty (or `uncertainty`, JSON laid on it; empty: the scene's): the report (JSON).
        std::string robustness(const std::string &resultJson, std::size_t samples, std::uint32_t seed = 1,
                               const std::string &uncertainty = "") const
        {
            char *text = nullptr;
            detail::check(kpmp_robustness_json(handle_.get(), resultJson.data(), resultJson.size(),
                                               uncertainty.empty() ? nullptr : uncertainty.c_str(), samples, seed,
                                               &text));
            return detail::take(text);
        }
        /// The scene file this scene is (a derived one's with its start and goal).
        std::string json() const
        {
            char *text = nullptr;
            detail::check(kpmp_scene_json(handle_.get(), &text));
            return detail::take(text);
        }
        Goal goal() const
        {
            kpmp_goal g{};
            g.struct_size = sizeof g;
            detail::check(kpmp_scene_goal(handle_.get(), &g));
            return Goal{g.x, g.y, g.tolerance, g.has_heading != 0, g.heading, g.heading_tolerance,
                        g.object ? g.object : ""};
        }
        /// The objects this scene's goal places (goal.place), in its order.
        std::vector<Place> places() const
        {
            std::vector<Place> out;
            for (std::size_t k = 0; k < kpmp_scene_place_count(handle_.get()); ++k)
            {
                kpmp_place p{};
                p.struct_size = sizeof p;
                detail::check(kpmp_scene_place(handle_.get(), k, &p));
                out.push_back(Place{p.object, p.x, p.y, p.tolerance, p.has_heading != 0, p.heading, p.heading_tolerance});
            }
            return out;
        }
        State startState() const
        {
            kpmp_state *s = nullptr;
            detail::check(kpmp_state_from_scene(handle_.get(), &s));
            return State(s);
        }
        /// This scene's file with `state` as its start and `goal` as its goal, loaded without file I/O.
        static Scene derive(const State &state, const Goal &goal)
        {
            const kpmp_goal g = goal.c();
            kpmp_scene *s = nullptr;
            detail::check(kpmp_scene_derive(&s, state.get(), &g));
            return Scene(s);
        }
        /// The same with objects to place, beside `goal` (null: the objects alone).
        static Scene derive(const State &state, const std::vector<Place> &places, const Goal *goal = nullptr)
        {
            std::vector<kpmp_place> c;
            for (const Place &p : places)
                c.push_back(p.c());
            const kpmp_goal g = goal ? goal->c() : kpmp_goal{};
            kpmp_scene *s = nullptr;
            detail::check(kpmp_scene_derive_places(&s, state.get(), goal ? &g : nullptr, c.data(), c.size()));
            return Scene(s);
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
        std::string planner() const
        {
            return kpmp_solution_planner(handle_.get());
        }
        kpmp_mode mode() const
        {
            return kpmp_solution_mode(handle_.get());
        }
        std::size_t stepCount() const
        {
            return kpmp_solution_step_count(handle_.get());
        }
        /// Every robot body's pose at state `index` (kpmp_solution_robot_body_count bodies).
        std::vector<Pose> robotBodies(std::size_t index) const
        {
            std::vector<Pose> out(kpmp_solution_robot_body_count(handle_.get()));
            for (std::size_t b = 0; b < out.size(); ++b)
                detail::check(kpmp_solution_robot_body_pose(handle_.get(), index, b, &out[b]));
            return out;
        }
        /// Step `index`: the tool's force, duration, range, location, contact, power.
        /// How each object to place ends up at the path's end (goal.place's order).
        std::vector<kpmp_place_outcome> placed() const
        {
            std::vector<kpmp_place_outcome> out(kpmp_solution_place_count(handle_.get()));
            for (std::size_t k = 0; k < out.size(); ++k)
            {
                out[k].struct_size = sizeof out[k];
                detail::check(kpmp_solution_place_outcome(handle_.get(), k, &out[k]));
            }
            return out;
        }
        kpmp_step_info step(std::size_t index) const
        {
            kpmp_step_info info{};
            info.struct_size = sizeof info;
            detail::check(kpmp_solution_step(handle_.get(), index, &info));
            return info;
        }
        /// The torques of step `index` (a car's per tyre and its steering, an arm's per joint).
        std::vector<double> stepTorques(std::size_t index) const
        {
            std::size_t n = 0;
            detail::check(kpmp_solution_step_torques(handle_.get(), index, nullptr, 0, &n));
            std::vector<double> out(n);
            detail::check(kpmp_solution_step_torques(handle_.get(), index, out.data(), n, &n));
            return out;
        }
        /// State `index` of the path as a world state to edit or plan from.
        State state(std::size_t index) const
        {
            kpmp_state *s = nullptr;
            detail::check(kpmp_state_from_solution(handle_.get(), index, &s));
            return State(s);
        }
        /// The rest of the plan from step `index`, re-simulated from `measured`.
        kpmp_execution_check checkFrom(std::size_t index, const State &measured, double tolerance = 0.0) const
        {
            kpmp_execution_check c{};
            c.struct_size = sizeof c;
            detail::check(kpmp_solution_check_from(handle_.get(), index, measured.get(), tolerance, &c));
            return c;
        }
        /// The plan's forces and torques played in `samples` worlds drawn from its scene's
        /// uncertainty (or `uncertainty`, JSON laid on it; empty: the scene's).
        kpmp_robustness robustness(std::size_t samples, std::uint32_t seed = 1,
                                   const std::string &uncertainty = "") const
        {
            kpmp_robustness r{};
            r.struct_size = sizeof r;
            detail::check(kpmp_solution_robustness(handle_.get(), uncertainty.empty() ? nullptr : uncertainty.c_str(),
                                                   samples, seed, &r));
            return r;
        }

    private:
        friend class Planner;
        friend class Query;
        friend class Executor;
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
            detail::check(kpmp_planner_def_init(&def_, sizeof def_));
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
        /// Spreads laid on the scene's for robust planning's drawn worlds (JSON text, as
        /// kpmp_planner_set_uncertainty takes it; empty: the scene's own).
        Planner &uncertainty(const std::string &json)
        {
            uncertainty_ = json;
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
            if (!uncertainty_.empty())
                detail::check(kpmp_planner_set_uncertainty(p, uncertainty_.c_str()));
            kpmp_solution *s = nullptr;
            detail::check(kpmp_planner_solve(p, &s));
            return Solution(s);
        }
        /// A query in slices from `state` to `goal` with this planner's settings (Query below).
        class Query query(const State *state = nullptr, const Goal *goal = nullptr);
        /// The kernel's closed loop from `state` to `goal` with this planner's settings (Executor below).
        class Executor executor(const kpmp_executor_def &def, const State *state = nullptr, const Goal *goal = nullptr);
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
        std::string uncertainty_;
        std::unique_ptr<kpmp_planner, detail::Deleter<kpmp_planner, kpmp_planner_destroy>> planner_;
        std::atomic<kpmp_planner *> running_{nullptr};
    };

    /// A query a frame loop advances in slices (kpmp.h, kpmp_query_*).
    class Query
    {
    public:
        /// At most `propagations` steps (0: no bound) or `milliseconds` (0: no bound) more.
        kpmp_query_status advance(std::size_t propagations, double milliseconds = 0.0)
        {
            kpmp_query_status status = KPMP_QUERY_RUNNING;
            detail::check(kpmp_query_advance(handle_.get(), propagations, milliseconds, &status));
            return status;
        }
        Solution best()
        {
            kpmp_solution *s = nullptr;
            detail::check(kpmp_query_best(handle_.get(), &s));
            return Solution(s);
        }
        Solution finish()
        {
            kpmp_solution *s = nullptr;
            detail::check(kpmp_query_finish(handle_.get(), &s));
            return Solution(s);
        }
        /// The result if the query is over within `milliseconds` of more work (0: a look only), else
        /// nothing: the call returns within the budget (kpmp_query_finish_within).
        std::optional<Solution> finishWithin(double milliseconds)
        {
            kpmp_solution *s = nullptr;
            kpmp_query_status status = KPMP_QUERY_RUNNING;
            detail::check(kpmp_query_finish_within(handle_.get(), milliseconds, &status, &s));
            if (!s)
                return std::nullopt;
            return Solution(s);
        }
        /// Asks the query to stop: the following advances wind it down (kpmp_query_cancel).
        void cancel()
        {
            detail::check(kpmp_query_cancel(handle_.get()));
        }
        /// Its work so far and, once over, why it ended (kpmp_query_progress).
        kpmp_query_info progress() const
        {
            kpmp_query_info info{};
            info.struct_size = sizeof info;
            detail::check(kpmp_query_progress(handle_.get(), &info));
            return info;
        }

    private:
        friend class Planner;
        explicit Query(kpmp_query *q) : handle_(q)
        {
        }
        std::unique_ptr<kpmp_query, detail::Deleter<kpmp_query, kpmp_query_destroy>> handle_;
    };

    /// A plan carried out closed loop in a world the host owns (kpmp.h, kpmp_executor_*): call
    /// step() once per Box2D step with the measured state, and apply the command it gives.
    class Executor
    {
    public:
        kpmp_command step(const State &measured)
        {
            kpmp_command c{};
            c.struct_size = sizeof c;
            detail::check(kpmp_executor_step(handle_.get(), measured.get(), &c));
            return c;
        }
        /// The plan being executed.
        Solution plan() const
        {
            kpmp_solution *s = nullptr;
            detail::check(kpmp_executor_plan(handle_.get(), &s));
            return Solution(s);
        }
        /// Why the last plan could not begin, or its check failed ("" if none did).
        std::string problem() const
        {
            return kpmp_executor_problem(handle_.get());
        }
        static kpmp_executor_def defaults() noexcept
        {
            kpmp_executor_def def{};
            kpmp_executor_def_init(&def);
            return def;
        }

    private:
        friend class Planner;
        explicit Executor(kpmp_executor *e) : handle_(e)
        {
        }
        std::unique_ptr<kpmp_executor, detail::Deleter<kpmp_executor, kpmp_executor_destroy>> handle_;
    };

    namespace detail
    {
        /// A C planner with `def`, the parameters and the spreads: what a query or an executor copies.
        inline std::unique_ptr<kpmp_planner, Deleter<kpmp_planner, kpmp_planner_destroy>>
        makePlanner(const kpmp_scene *scene, const kpmp_planner_def &def,
                    const std::vector<std::pair<std::string, double>> &params, const std::string &uncertainty)
        {
            kpmp_planner *p = nullptr;
            check(kpmp_planner_create(&p, scene, &def));
            std::unique_ptr<kpmp_planner, Deleter<kpmp_planner, kpmp_planner_destroy>> planner(p);
            for (const auto &[key, value] : params)
                check(kpmp_planner_set_param(p, key.c_str(), value));
            if (!uncertainty.empty())
                check(kpmp_planner_set_uncertainty(p, uncertainty.c_str()));
            return planner;
        }
    }  // namespace detail

    inline Query Planner::query(const State *state, const Goal *goal)
    {
        def_.planner = name_.empty() ? nullptr : name_.c_str();
        const auto planner = detail::makePlanner(scene_.get(), def_, params_, uncertainty_);
        const kpmp_goal g = goal ? goal->c() : kpmp_goal{};
        kpmp_query *q = nullptr;
        detail::check(kpmp_query_begin(&q, planner.get(), state ? state->get() : nullptr, goal ? &g : nullptr));
        return Query(q);  // the query keeps what it needs of the planner
    }

    inline Executor Planner::executor(const kpmp_executor_def &def, const State *state, const Goal *goal)
    {
        def_.planner = name_.empty() ? nullptr : name_.c_str();
        const auto planner = detail::makePlanner(scene_.get(), def_, params_, uncertainty_);
        const kpmp_goal g = goal ? goal->c() : kpmp_goal{};
        kpmp_executor *e = nullptr;
        detail::check(
            kpmp_executor_create(&e, planner.get(), state ? state->get() : nullptr, goal ? &g : nullptr, &def));
        return Executor(e);  // the executor keeps what it needs of the planner
    }
}  // namespace kpmp

#endif  // KPMP_KPMP_HPP
