#pragma once
// Robust planning (the planner parameter robust.particles K): beside the
// nominal world every propagation simulates K worlds drawn from the scene's
// uncertainty (their masses and frictions, each from its own start), under
// the actuation the reasoning chose on the nominal state, as an executor that
// plays the plan back would. Each world's state along a branch of the tree is
// kept here, found by the nominal state it goes with (the tree holds the
// nominal states only). A world that breaks a rule is lost for that branch; a
// world that reaches the goal has arrived (an executor stops there). A state is
// valid when its nominal world is and at least the share p of the K + 1 worlds
// are still going or arrived; the goal is met when the nominal world is in it
// and at least p of the K + 1 have arrived (docs/robustness.md).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <unordered_map>
#include <vector>

#include "physics/world_state.hpp"
#include "robot/robot_model.hpp"
#include "scene/scene.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    class Problem;

    /// One drawn world a robust search simulates (robustness/drawn_world.hpp draws it): its scene, with
    /// the drawn masses and frictions, its geometry and its settled start.
    struct ParticleWorld
    {
        const Scene *scene = nullptr;
        const SceneGeometry *geometry = nullptr;
        WorldState start;
        /// Its robot is the nominal one (the scene spreads nothing of the robot): where its robot
        /// stands as the nominal world's and nothing is in its reach, a step moves it as it moves
        /// the nominal robot.
        bool robotAsNominal = false;
    };

    /// How a drawn world fares along the branch to a state.
    enum class ParticleFate : std::uint8_t
    {
        Going,    ///< every state so far keeps the rules, the goal not yet reached
        Broken,   ///< a state broke a rule: the plan fails in this world
        Arrived,  ///< it reached the goal, keeping the rules on the way
    };

    /// The drawn worlds' states that go with one nominal state.
    struct Particles
    {
        std::vector<WorldState> states;
        std::vector<ParticleFate> fates;
    };

    /// A second thread that takes one propagation's drawn worlds beside the caller: the worlds of
    /// one propagation share two cores. Each world's result is the same whichever thread
    /// simulates it.
    class HelperThread
    {
    public:
        HelperThread();
        ~HelperThread();
        HelperThread(const HelperThread &) = delete;
        HelperThread &operator=(const HelperThread &) = delete;
        /// Runs `job` on the helper; false when it is busy with another caller's (run it yourself).
        bool start(std::function<void()> job);
        /// Waits for the job start() gave it.
        void wait();

    private:
        void loop();
        std::mutex mutex_;
        std::condition_variable wake_, finished_;
        std::function<void()> job_;
        bool pending_ = false, busy_ = false, quit_ = false;
        std::thread thread_;
    };

    class RobustWorlds
    {
    public:
        /// `share`: p, of the K + 1 worlds (the nominal one counted). `helper`: share each
        /// propagation's worlds with a second thread.
        RobustWorlds(std::vector<ParticleWorld> worlds, double share, bool helper);

        std::size_t count() const
        {
            return worlds_.size();
        }
        double share() const
        {
            return share_;
        }
        /// How many of the K + 1 worlds must go on (or arrive): ceil(p (K + 1)).
        std::size_t needed() const
        {
            return needed_;
        }
        /// The particles of the start: each world's own start. `start` as the tree holds it.
        void setStart(const Problem &problem, const WorldState &start);
        /// One propagation of the drawn worlds: begun once the nominal step's actuation is chosen,
        /// beside the nominal simulation, and finished after it.
        struct Propagation
        {
            std::shared_ptr<Particles> after;  ///< null: the start's particles are unknown (find())
            const Problem *problem = nullptr;
            const WorldState *from = nullptr;
            Actuation actuation;
            int boxSteps = 0;
            std::vector<char> waits;           ///< world k may take the nominal robot's step if it meets nothing (begin())
            std::atomic<std::size_t> next{0};  ///< the next world not yet taken, by either thread
            HelperThread *helper = nullptr;    ///< set while the helper works on it

            Propagation() = default;
            Propagation(const Propagation &) = delete;
            Propagation &operator=(const Propagation &) = delete;
            ~Propagation();
        };
        /// Starts carrying the particles of `from` (as the tree holds it) under `a` for `boxSteps`
        /// Box2D steps: the helper thread simulates the worlds that cannot follow the nominal robot
        /// while the caller simulates the nominal step.
        void begin(const Problem &problem, const WorldState &from, const Actuation &a, int boxSteps,
                   Propagation &g) const;
        /// Ends it and keeps the particles for `to` (the nominal result, as the tree holds it).
        /// `robotAlone`: the nominal step simulated no object and ran to its end
        /// (StepOutcome::robotAlone). Then a drawn world whose robot is the nominal one, stands where
        /// the nominal robot stood and has nothing in its reach takes the nominal robot's end without
        /// a simulation of its own: its Box2D world would have been the nominal one's, body for body,
        /// and its objects stay.
        void finish(Propagation &g, const WorldState &to, bool robotAlone) const;
        /// The particles that go with nominal state `w` (as the tree holds it); null when none were
        /// propagated to it (counted: misses()).
        std::shared_ptr<const Particles> find(const WorldState &w) const;
        /// Of the K + 1 worlds at `w`, how many are going or arrived (the nominal one counted as going).
        std::size_t alive(const Particles &p) const;
        /// Of the K drawn worlds at `w`, how many have arrived.
        std::size_t arrived(const Particles &p) const;
        std::size_t misses() const
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            return misses_;
        }
        /// Drawn-world steps taken from the nominal robot's (finish()) and simulated.
        std::size_t followedSteps() const
        {
            return followed_.load(std::memory_order_relaxed);
        }
        std::size_t simulatedSteps() const
        {
            return simulated_.load(std::memory_order_relaxed);
        }
        std::size_t stored() const
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            return map_.size();
        }

    private:
        static std::uint64_t key(const WorldState &w);
        void store(const WorldState &w, std::shared_ptr<const Particles> p) const;

        /// Takes the worlds of `g` not yet taken, one at a time: simulates each that cannot follow
        /// the nominal robot, and leaves the others to finish().
        void advanceUntaken(Propagation &g) const;
        /// Carries drawn world k of `p` one step on by simulating it, or (`to`: the nominal step's
        /// end) as the nominal robot went; its fate updated.
        void advance(const Problem &problem, Particles &p, std::size_t k, const Actuation &a, int boxSteps,
                     const WorldState *to) const;
        /// Can world k, at `s`, take the nominal robot's step from `from`, if that step is robotAlone?
        bool followsNominal(std::size_t k, const WorldState &s, const WorldState &from, const Actuation &a,
                            int boxSteps) const;

        std::vector<ParticleWorld> worlds_;
        std::unique_ptr<HelperThread> helper_;
        double share_;
        std::size_t needed_;
        mutable std::mutex mutex_;
        mutable std::unordered_map<std::uint64_t, std::shared_ptr<const Particles>> map_;
        mutable std::size_t misses_ = 0;
        mutable std::atomic<std::size_t> followed_{0}, simulated_{0};
    };
}  // namespace kpmp
