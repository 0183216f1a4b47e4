// Robust planning in a solve (the planner parameters robust.particles and
// robust.success_share; planning/robust_worlds.hpp): the worlds drawn once per
// solve, handed to each search's problem, and the returned path played in them.
#include <cmath>
#include <thread>

#include "session/planner_session.hpp"
#include "robustness/plan_judge.hpp"
#include "robustness/robustness.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "planning/problem.hpp"
#include "robot/robot_kind.hpp"
#include "scene/uncertainty_json.hpp"

namespace kpmp
{
    namespace
    {
        /// The seed the planning worlds are drawn with: derived from the solve's, so the worlds
        /// `kpmp robustness` draws with the same number are other worlds.
        std::uint32_t planningWorldsSeed(std::uint32_t seed)
        {
            const auto s = static_cast<std::uint32_t>(splitmix64(0x726f627573742d77ull ^ seed));
            return s == 0 ? 1u : s;
        }

        /// The seed of the worlds that judge shortcut edits: other worlds than the planning ones
        /// and than those `kpmp robustness` draws.
        std::uint32_t shortcutWorldsSeed(std::uint32_t seed)
        {
            const auto s = static_cast<std::uint32_t>(splitmix64(0x726f627573742d63ull ^ seed));
            return s == 0 ? 1u : s;
        }
    }  // namespace

    void PlannerSession::setUncertainty(const std::string &json)
    {
        if (json.empty())
        {
            uncertainScene_.reset();
            return;
        }
        Scene s = scene_->scene;
        applyUncertaintyText(s, json);
        validateRobot(s);  // the robot's spreads are its kind's to allow
        uncertainScene_ = std::move(s);
    }

    std::size_t PlannerSession::robustParticles() const
    {
        return static_cast<std::size_t>(parameterValue(settings_.parameters, "robust.particles"));
    }

    void PlannerSession::drawRobustWorlds()
    {
        drawn_.clear();
        const std::size_t k = robustParticles();
        if (k == 0)
            return;
        const Scene &from = uncertainScene_ ? *uncertainScene_ : scene_->scene;
        if (!from.uncertain())
            throw Error(KPMP_E_INVALID_ARGUMENT,
                        "robust.particles: the scene states no uncertainty to draw worlds from (a scene's "
                        "\"uncertainty\", or spreads given at run time: docs/scene-format.md)");
        const std::uint32_t seed = planningWorldsSeed(settings_.seed);
        for (std::size_t i = 0; i < k; ++i)
            drawn_.push_back(drawWorld(from, seed, i, k));  // stratified: the few worlds span each spread
    }

    void PlannerSession::armRobust(Problem &problem) const
    {
        if (drawn_.empty())
            return;
        std::vector<ParticleWorld> worlds;
        for (const std::unique_ptr<DrawnWorld> &w : drawn_)
            worlds.push_back(particleWorld(*w));
        // Each propagation's worlds shared with a second thread, where the machine has a second core.
        problem.setRobust(std::make_unique<RobustWorlds>(
            std::move(worlds), parameterValue(settings_.parameters, "robust.success_share"),
            std::thread::hardware_concurrency() > 1));
    }

    std::vector<std::unique_ptr<DrawnWorld>> PlannerSession::drawShortcutWorlds() const
    {
        std::vector<std::unique_ptr<DrawnWorld>> worlds;
        const auto n = static_cast<std::size_t>(parameterValue(settings_.parameters, "robust.shortcut_worlds"));
        const Scene &from = uncertainScene_ ? *uncertainScene_ : scene_->scene;
        const std::uint32_t seed = shortcutWorldsSeed(settings_.seed);
        for (std::size_t i = 0; i < n; ++i)
        {
            // A world whose start never comes to rest judges nothing (the planning worlds settled:
            // the search ran). Left out, so the path the search found is never lost over it.
            try
            {
                worlds.push_back(drawWorld(from, seed, i, n));
            }
            catch (const Error &)
            {
            }
        }
        return worlds;
    }

    std::vector<ParticleWorld> PlannerSession::judgeWorlds(const std::vector<std::unique_ptr<DrawnWorld>> &more,
                                                           const Problem &judge) const
    {
        const LoadedScene &ls = *scene_;
        std::vector<ParticleWorld> worlds(1, ParticleWorld{&ls.scene, ls.geometry.get(), WorldState{}, true});
        judge.startState(worlds[0].start);
        for (const auto *drawn : {&drawn_, &more})
            for (const std::unique_ptr<DrawnWorld> &w : *drawn)
                worlds.push_back(particleWorld(*w));
        return worlds;
    }

    void PlannerSession::judgeRobust(Solution &sol) const
    {
        if (drawn_.empty())
            return;
        sol.robustParticles = drawn_.size();
        sol.robustShare = parameterValue(settings_.parameters, "robust.success_share");
        const LoadedScene &ls = *scene_;
        const Problem judge(ls.scene, *ls.geometry, *ls.reasoner, sol.mode, 1, 1, 1);
        const PlanJudge planned(judge, judgeWorlds({}, judge), playedSteps(ls.scene, sol.steps), drawn_.size() + 1);
        sol.robustPlannedShare = sol.steps.empty() ? 0.0
                                                   : static_cast<double>(planned.successes().first) /
                                                         static_cast<double>(drawn_.size() + 1);
    }
}  // namespace kpmp
