#include "planning/robust_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/random.hpp"
#include "physics/goal_pose.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"
#include "world/physics_world.hpp"
#include "world/reach.hpp"

namespace kpmp
{
    HelperThread::HelperThread() : thread_([this] { loop(); })
    {
    }

    HelperThread::~HelperThread()
    {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            quit_ = true;
        }
        wake_.notify_one();
        thread_.join();
    }

    bool HelperThread::start(std::function<void()> job)
    {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (busy_)
                return false;
            busy_ = pending_ = true;
            job_ = std::move(job);
        }
        wake_.notify_one();
        return true;
    }

    void HelperThread::wait()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        finished_.wait(lock, [this] { return !pending_; });
        busy_ = false;
    }

    void HelperThread::loop()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;)
        {
            wake_.wait(lock, [this] { return quit_ || (pending_ && job_); });
            if (quit_)
                return;
            std::function<void()> job = std::move(job_);
            job_ = nullptr;
            lock.unlock();
            job();
            lock.lock();
            pending_ = false;
            finished_.notify_one();
        }
    }

    RobustWorlds::RobustWorlds(std::vector<ParticleWorld> worlds, double share, bool helper)
      : worlds_(std::move(worlds))
      , helper_(helper && worlds_.size() > 1 ? std::make_unique<HelperThread>() : nullptr)
      , share_(share)
      , needed_(static_cast<std::size_t>(std::ceil(share * static_cast<double>(worlds_.size() + 1) - 1e-9)))
    {
    }

    std::uint64_t RobustWorlds::key(const WorldState &w)
    {
        // The nominal state's bits: a propagation is a function of its start, so two branches
        // that reach the same bits are the same branch as far as any world can tell.
        std::uint64_t h = w.bodies.size();
        for (const BodyState &b : w.bodies)
            for (double v : {b.pose.x, b.pose.y, b.pose.theta, b.vx, b.vy, b.w})
            {
                std::uint64_t bits;
                std::memcpy(&bits, &v, sizeof bits);
                h = splitmix64(h ^ bits);
            }
        return h;
    }

    void RobustWorlds::store(const WorldState &w, std::shared_ptr<const Particles> p) const
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        map_[key(w)] = std::move(p);
    }

    void RobustWorlds::setStart(const Problem &problem, const WorldState &start)
    {
        auto p = std::make_shared<Particles>();
        const auto &checker =
            *static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        for (const ParticleWorld &world : worlds_)
        {
            WorldState s = world.start;
            problem.space().settle(s);
            p->fates.push_back(!checker.whyInvalid(s).empty()       ? ParticleFate::Broken
                               : goalReached(problem.scene().goal, s) ? ParticleFate::Arrived
                                                                      : ParticleFate::Going);
            p->states.push_back(std::move(s));
        }
        store(start, std::move(p));
    }

    bool RobustWorlds::followsNominal(std::size_t k, const WorldState &s, const WorldState &from, const Actuation &a,
                                      int boxSteps) const
    {
        if (!worlds_[k].robotAsNominal || s.robotBodies != from.robotBodies)
            return false;
        // The robot's bodies (at the front, contiguous) as the nominal world's, bit for bit.
        if (std::memcmp(s.bodies.data(), from.bodies.data(), s.robotBodies * sizeof(BodyState)) != 0)
            return false;
        // Nothing of this world's in the robot's reach (nor moving): its step would build the
        // robot and the same fixed bodies the nominal step built, and nothing else.
        thread_local SimulatedBodies reach;
        bodiesInReach(*worlds_[k].scene, *worlds_[k].geometry, s, boxSteps * worlds_[k].scene->physics.timeStep, a,
                      reach);
        return reach.noObject();
    }

    void RobustWorlds::advance(const Problem &problem, Particles &p, std::size_t k, const Actuation &a, int boxSteps,
                               const WorldState *to) const
    {
        WorldState &s = p.states[k];
        std::string why;
        if (to)
        {
            // The nominal robot's end, as the tree holds it; the objects stay where they rest, as a
            // step gives back what it left out.
            std::copy(to->bodies.begin(), to->bodies.begin() + static_cast<long>(s.robotBodies), s.bodies.begin());
            for (std::size_t i = 0; i < s.objectCount(); ++i)
                s.object(i) = outOfReach(s.object(i), worlds_[k].geometry->movableCentre(i));
            problem.space().settle(s);
            why = static_cast<const PhysicsValidityChecker &>(*problem.si()->getStateValidityChecker()).whyInvalid(s);
            followed_.fetch_add(1, std::memory_order_relaxed);
        }
        else
        {
            why = playStep(problem, *worlds_[k].scene, *worlds_[k].geometry, s, a, boxSteps, false);
            simulated_.fetch_add(1, std::memory_order_relaxed);
        }
        if (!why.empty())
            p.fates[k] = ParticleFate::Broken;
        else if (goalReached(problem.scene().goal, s))
            p.fates[k] = ParticleFate::Arrived;
    }

    RobustWorlds::Propagation::~Propagation()
    {
        if (helper)
            helper->wait();  // the helper's job refers to this propagation
    }

    void RobustWorlds::advanceUntaken(Propagation &g) const
    {
        Particles &p = *g.after;
        for (std::size_t k = g.next.fetch_add(1, std::memory_order_relaxed); k < worlds_.size();
             k = g.next.fetch_add(1, std::memory_order_relaxed))
            if (p.fates[k] == ParticleFate::Going && !g.waits[k])
                advance(*g.problem, p, k, g.actuation, g.boxSteps, nullptr);
    }

    void RobustWorlds::begin(const Problem &problem, const WorldState &from, const Actuation &a, int boxSteps,
                             Propagation &g) const
    {
        const std::shared_ptr<const Particles> before = find(from);
        if (!before)
            return;  // counted by find(): the state's particles are unknown, so are its successors'
        g.after = std::make_shared<Particles>(*before);
        g.problem = &problem;
        g.from = &from;
        g.actuation = a;
        g.boxSteps = boxSteps;
        // A broken world stays broken and an arrived one has stopped; of the others, those that may
        // take the nominal robot's step wait for it.
        g.waits.assign(worlds_.size(), 0);
        bool simulate = false;
        for (std::size_t k = 0; k < worlds_.size(); ++k)
            if (g.after->fates[k] == ParticleFate::Going)
            {
                g.waits[k] = followsNominal(k, g.after->states[k], from, a, boxSteps) ? 1 : 0;
                simulate = simulate || !g.waits[k];
            }
        // Both threads take the next world not yet taken: the helper starts on them while this
        // thread simulates the nominal step, and this one joins when that is done. With none to
        // simulate (a step in free space before any push) the helper is not woken for nothing.
        if (simulate && helper_ && helper_->start([this, &g] { advanceUntaken(g); }))
            g.helper = helper_.get();
    }

    void RobustWorlds::finish(Propagation &g, const WorldState &to, bool robotAlone) const
    {
        if (!g.after)
            return;
        advanceUntaken(g);
        if (g.helper)
        {
            g.helper->wait();
            g.helper = nullptr;
        }
        for (std::size_t k = 0; k < worlds_.size(); ++k)
            if (g.waits[k])
                advance(*g.problem, *g.after, k, g.actuation, g.boxSteps, robotAlone ? &to : nullptr);
        store(to, std::move(g.after));
    }

    std::shared_ptr<const Particles> RobustWorlds::find(const WorldState &w) const
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        const auto it = map_.find(key(w));
        if (it == map_.end())
        {
            ++misses_;
            return nullptr;
        }
        return it->second;
    }

    std::size_t RobustWorlds::alive(const Particles &p) const
    {
        std::size_t n = 1;
        for (ParticleFate f : p.fates)
            n += f != ParticleFate::Broken ? 1 : 0;
        return n;
    }

    std::size_t RobustWorlds::arrived(const Particles &p) const
    {
        std::size_t n = 0;
        for (ParticleFate f : p.fates)
            n += f == ParticleFate::Arrived ? 1 : 0;
        return n;
    }
}  // namespace kpmp
