#include "planning/planner_factory.hpp"

#include <algorithm>
#include <cmath>

#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/planners/syclop/GridDecomposition.h>
#include <ompl/control/planners/syclop/SyclopEST.h>
#include <ompl/control/planners/syclop/SyclopRRT.h>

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

        /// A seeded planner of type P; `goalBias` < 0 keeps its own default.
        template <typename P>
        std::shared_ptr<Seeded<P>> withGoalBias(const Problem &problem, double goalBias)
        {
            auto p = std::make_shared<Seeded<P>>(problem.nextSeed(), problem.si());
            if (goalBias >= 0.0)
                p->setGoalBias(goalBias);
            return p;
        }
    }  // namespace

    const std::vector<std::string> &plannerNames()
    {
        static const std::vector<std::string> names{"kpiece", "rrt", "sycloprrt", "syclopest", "est", "pdst", "sst"};
        return names;
    }

    bool isPlannerName(const std::string &name)
    {
        const auto &n = plannerNames();
        return std::find(n.begin(), n.end(), name) != n.end();
    }

    ob::PlannerPtr makePlanner(const std::string &name, const Problem &problem, const PlannerParameters &params)
    {
        const double goalBias = params.goalBias;
        const oc::SpaceInformationPtr &si = problem.si();
        if (name == "kpiece")
            return withGoalBias<oc::KPIECE1>(problem, goalBias);
        if (name == "rrt")
            return withGoalBias<oc::RRT>(problem, goalBias);
        if (name == "est")
            return withGoalBias<oc::EST>(problem, goalBias);
        if (name == "pdst")
            return withGoalBias<oc::PDST>(problem, goalBias);
        if (name == "sst")
        {
            // SST optimises path length (OMPL's default objective, set explicitly by
            // the problem); it samples controls with no state, which the normalised control serves.
            auto p = withGoalBias<WitnessFreeingSST>(problem, goalBias);
            if (params.selectionRadius > 0.0)
                p->setSelectionRadius(params.selectionRadius);
            if (params.pruningRadius > 0.0)
                p->setPruningRadius(params.pruningRadius);
            return p;
        }
        if (name == "sycloprrt" || name == "syclopest")
        {
            auto grid = std::make_shared<WorkspaceGrid>(problem, params.gridCells);
            std::shared_ptr<oc::Syclop> p;
            if (name == "sycloprrt")
                p = std::make_shared<Seeded<oc::SyclopRRT>>(problem.nextSeed(), si, grid);
            else
                p = std::make_shared<Seeded<oc::SyclopEST>>(problem.nextSeed(), si, grid);
            p->setNumFreeVolumeSamples(kSyclopFreeVolumeSamples);
            return p;
        }
        throw Error(KPMP_E_INVALID_ARGUMENT, "planner: unknown name \"" + name + "\"");
    }
}  // namespace kpmp
