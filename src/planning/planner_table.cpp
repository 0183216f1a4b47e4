#include "planning/planner_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/planners/syclop/GridDecomposition.h>
#include <ompl/control/planners/syclop/SyclopEST.h>
#include <ompl/control/planners/syclop/SyclopRRT.h>

#include <sstream>

#include "core/error.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kpmp
{
    namespace
    {
        constexpr int kSyclopFreeVolumeSamples = 2000;  // OMPL's 100000 costs seconds of validity checks

        /// SyCLoP's decomposition: a grid over the workspace, addressed by the robot's position.
        class WorkspaceGrid : public oc::GridDecomposition
        {
        public:
            WorkspaceGrid(const Problem &problem, int cells)
              : oc::GridDecomposition(cells, 2, bounds(problem.scene())), space_(problem.space())
            {
            }
            void project(const ob::State *s, std::vector<double> &coord) const override
            {
                const Vec2 p = space_.toolPosition(s);
                coord.assign({p.x, p.y});
            }
            void sampleFullState(const ob::StateSamplerPtr &sampler, const std::vector<double> &coord,
                                 ob::State *s) const override
            {
                sampler->sampleUniform(s);
                WorldState w;
                space_.read(s, w);
                space_.robot().placeTool(w, {coord[0], coord[1]}, std::nan(""));
                space_.write(w, s);
            }

        private:
            static ob::RealVectorBounds bounds(const Scene &scene)
            {
                ob::RealVectorBounds b(2);
                b.setLow(0, scene.workspace.min.x);
                b.setHigh(0, scene.workspace.max.x);
                b.setLow(1, scene.workspace.min.y);
                b.setHigh(1, scene.workspace.max.y);
                return b;
            }
            const PushStateSpace &space_;
        };
        /// OMPL 1.5.2's SST deletes its witnesses without freeing the state and
        /// control each one allocated (found by the C ABI fuzzer under
        /// LeakSanitizer): free them before SST's own clean-up runs.
        class WitnessFreeingSST : public oc::SST
        {
        public:
            using oc::SST::SST;
            ~WitnessFreeingSST() override
            {
                freeWitnessMemory();
            }
            void clear() override
            {
                freeWitnessMemory();
                oc::SST::clear();
            }

        private:
            void freeWitnessMemory()
            {
                if (!witnesses_)
                    return;
                std::vector<Motion *> witnesses;
                witnesses_->list(witnesses);
                for (Motion *w : witnesses)
                {
                    if (w->state_)
                        si_->freeState(w->state_);
                    if (w->control_)
                        siC_->freeControl(w->control_);
                    w->state_ = nullptr;
                    w->control_ = nullptr;
                }
            }
        };

        /// Planner P whose own random stream is seeded from the planner's seed.
        /// OMPL seeds a planner's `rng_` from its process-wide seed generator,
        /// which every RNG constructed anywhere in the process draws from: on
        /// its own, a seed's result would depend on what other threads
        /// constructed at the same moment.
        template <typename P>
        class Seeded : public P
        {
        public:
            template <typename... Args>
            explicit Seeded(std::uint32_t seed, Args &&...args) : P(std::forward<Args>(args)...)
            {
                this->rng_.setLocalSeed(seed);
            }
        };

        /// The value of `p` in `values`, or its fallback.
        double valueOf(const ParameterValues &values, const PlannerParameter &p)
        {
            const auto it = values.find(p.key);
            return it == values.end() ? p.fallback : it->second;
        }

        constexpr double kOwnDefault = std::numeric_limits<double>::quiet_NaN();

        const PlannerParameter kGoalBias{"goal_bias", false, 0.0, 1.0, kOwnDefault,
                                         "probability of growing the tree towards a goal sample (OMPL's default 0.05)"};
        const PlannerParameter kGridCells{"grid_cells", true, 2.0, 200.0, 12.0,
                                          "cells per side of SyCLoP's workspace grid"};
        const PlannerParameter kSelectionRadius{"selection_radius", false, 1e-4, 1e3, kOwnDefault,
                                                "SST's selection radius (OMPL's default 0.2)"};
        const PlannerParameter kPruningRadius{"pruning_radius", false, 1e-4, 1e3, kOwnDefault,
                                              "SST's pruning radius (OMPL's default 0.1)"};

        const PlannerParameter kDirectedSamples{
            "directed_samples", true, 1.0, 64.0, 1.0,
            "controls each extension tries from the tree state towards its target, keeping the one that ends "
            "nearest (OMPL's SimpleDirectedControlSampler k; each costs a propagation)"};

        const PlannerParameter kPlaceStages{
            "place_stages", true, 0.0, 1.0, 0.0,
            "with several objects to place (goal.place): 1 plans them one after another, each search from the "
            "state the last left, 0 in one search"};

        const PlannerParameter kRobustParticles{
            "robust.particles", true, 0.0, 64.0, 0.0,
            "robust planning: each propagation also simulates this many worlds drawn from the scene's uncertainty "
            "(0: off); a state is valid, and the goal met, when robust.success_share of the worlds are"};
        const PlannerParameter kRobustShare{
            "robust.success_share", false, 0.01, 1.0, 0.9,
            "robust planning: the share of the robust.particles + 1 worlds (the nominal one counted) that must keep "
            "the rules, and reach the goal"};
        const PlannerParameter kRobustShortcutWorlds{
            "robust.shortcut_worlds", true, 0.0, 256.0, 32.0,
            "robust planning: besides the planning worlds, this many more drawn worlds judge a shortcut edit, kept "
            "only when the path succeeds in no fewer of the planning worlds and no fewer of them all (0: the "
            "planning worlds alone)"};

        /// A seeded planner of type P with its goal bias, when one is given.
        template <typename P>
        std::shared_ptr<Seeded<P>> withGoalBias(const Problem &problem, const ParameterValues &values)
        {
            auto p = std::make_shared<Seeded<P>>(problem.nextSeed(), problem.si());
            const double goalBias = valueOf(values, kGoalBias);
            if (!std::isnan(goalBias))
                p->setGoalBias(goalBias);
            return p;
        }

        template <typename P>
        ob::PlannerPtr makeWithGoalBias(const Problem &problem, const ParameterValues &values)
        {
            return withGoalBias<P>(problem, values);
        }

        ob::PlannerPtr makeSst(const Problem &problem, const ParameterValues &values)
        {
            // SST optimises path length (OMPL's default objective, set explicitly by
            // the problem); it samples controls with no state, which the normalised control serves.
            auto p = withGoalBias<WitnessFreeingSST>(problem, values);
            const double selection = valueOf(values, kSelectionRadius), pruning = valueOf(values, kPruningRadius);
            if (!std::isnan(selection))
                p->setSelectionRadius(selection);
            if (!std::isnan(pruning))
                p->setPruningRadius(pruning);
            return p;
        }

        template <typename P>
        ob::PlannerPtr makeSyclop(const Problem &problem, const ParameterValues &values)
        {
            auto grid = std::make_shared<WorkspaceGrid>(problem, static_cast<int>(valueOf(values, kGridCells)));
            auto p = std::make_shared<Seeded<P>>(problem.nextSeed(), problem.si(), grid);
            p->setNumFreeVolumeSamples(kSyclopFreeVolumeSamples);
            return p;
        }
    }  // namespace

    const std::vector<PlannerRow> &plannerTable()
    {
        static const std::vector<PlannerRow> table{
            {"kpiece", "KPIECE1: grows the tree from the least explored cells of a grid over the tool's position",
             {&kGoalBias, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds}, makeWithGoalBias<oc::KPIECE1>},
            {"rrt", "RRT: grows the tree from the node nearest to a random state", {&kGoalBias, &kDirectedSamples, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds},
             makeWithGoalBias<oc::RRT>},
            {"sycloprrt", "SyCLoP with RRT: leads through a workspace grid, RRT inside the cells",
             {&kGridCells, &kDirectedSamples, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds}, makeSyclop<oc::SyclopRRT>},
            {"syclopest", "SyCLoP with EST: leads through a workspace grid, EST inside the cells",
             {&kGridCells, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds}, makeSyclop<oc::SyclopEST>},
            {"est", "EST: expands from sparsely explored regions of a projection", {&kGoalBias, &kDirectedSamples, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds},
             makeWithGoalBias<oc::EST>},
            {"pdst", "PDST: path-directed subdivision trees over a projection", {&kGoalBias, &kDirectedSamples, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds},
             makeWithGoalBias<oc::PDST>},
            {"sst", "SST: stable sparse trees, optimising path length until the limit",
             {&kGoalBias, &kSelectionRadius, &kPruningRadius, &kPlaceStages, &kRobustParticles, &kRobustShare, &kRobustShortcutWorlds}, makeSst},
        };
        return table;
    }

    const PlannerRow *findPlanner(const std::string &name)
    {
        for (const PlannerRow &row : plannerTable())
            if (name == row.name)
                return &row;
        return nullptr;
    }

    std::string plannerNameList()
    {
        std::string out;
        for (const PlannerRow &row : plannerTable())
            out += std::string(out.empty() ? "" : ", ") + "\"" + row.name + "\"";
        return out;
    }

    double parameterValue(const ParameterValues &values, const std::string &key)
    {
        const auto it = values.find(key);
        if (it != values.end())
            return it->second;
        const PlannerParameter *p = findParameter(key);
        return p ? p->fallback : std::numeric_limits<double>::quiet_NaN();
    }

    const PlannerParameter *findParameter(const std::string &key)
    {
        for (const PlannerRow &row : plannerTable())
            for (const PlannerParameter *p : row.parameters)
                if (key == p->key)
                    return p;
        return nullptr;
    }

    bool hasParameter(const PlannerRow &row, const std::string &key)
    {
        for (const PlannerParameter *p : row.parameters)
            if (key == p->key)
                return true;
        return false;
    }

    void checkParameter(const PlannerParameter &p, double value, const std::string &path, kpmp_status status)
    {
        const auto number = [](double v) {
            std::ostringstream s;
            s << v;
            return s.str();
        };
        const bool whole = !p.integer || std::floor(value) == value;
        if (!(value >= p.min && value <= p.max) || !whole)
            throw Error(status, path + ": must be " + (p.integer ? "a whole number" : "a number") + " in [" +
                                    number(p.min) + ", " + number(p.max) + "]");
    }

    std::string plannerTableJson()
    {
        nlohmann::json planners = nlohmann::json::array();
        for (const PlannerRow &row : plannerTable())
        {
            nlohmann::json params = nlohmann::json::array();
            for (const PlannerParameter *p : row.parameters)
                params.push_back({{"key", p->key},
                                  {"type", p->integer ? "integer" : "real"},
                                  {"min", p->min},
                                  {"max", p->max},
                                  {"default", std::isnan(p->fallback) ? nlohmann::json() : nlohmann::json(p->fallback)},
                                  {"doc", p->doc}});
            planners.push_back({{"name", row.name}, {"doc", row.doc}, {"parameters", params}});
        }
        return nlohmann::json{{"planners", planners}}.dump(2);
    }
}  // namespace kpmp
