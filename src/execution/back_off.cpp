#include "execution/back_off.hpp"

#include <algorithm>
#include <cmath>

#include "checks/execution_check.hpp"
#include "core/error.hpp"
#include "physics/shapes.hpp"
#include "planning/validity_checker.hpp"
#include "world/physics_world.hpp"

namespace kpmp
{
    namespace
    {
        constexpr double kEfforts[] = {0.25, 1.0};  // gently first: a slow robot stops where it got out
        constexpr double kMaxPushSeconds = 0.5;
        constexpr int kHeadings = 16;

        double fastestBody(const WorldState &w)
        {
            double v = 0.0;
            for (const BodyState &b : w.bodies)
                v = std::max(v, std::hypot(b.vx, b.vy));
            return v;
        }

        const PhysicsValidityChecker &checkerOf(const Problem &p)
        {
            return *static_cast<const PhysicsValidityChecker *>(p.si()->getStateValidityChecker().get());
        }
    }  // namespace

    BackOff::BackOff(std::shared_ptr<const LoadedScene> scene, WorldState start, double clearance,
                     unsigned maxRestSteps, double restSpeed)
      : scene_(std::move(scene)),
        problem_(scene_->scene, *scene_->geometry, *scene_->reasoner, KPMP_MODE_PLAIN, 1, 1, 1),
        start_(std::move(start)),
        maxPushSteps_(static_cast<unsigned>(std::max(1L, std::lround(kMaxPushSeconds / scene_->scene.physics.timeStep)))),
        maxRestSteps_(maxRestSteps), clearance_(clearance), restSpeed_(restSpeed)
    {
        const RobotModel &robot = problem_.robot();
        for (const double effort : kEfforts)
        {
            for (int k = 0; k < kHeadings; ++k)
            {
                std::vector<double> u(problem_.controlDimension(), 0.0);
                robot.setEffort(effort, u.data());  // before aim: a car's aim keeps the effort's size
                robot.aim(start_, -M_PI + 2.0 * M_PI * k / kHeadings, u.data());
                pushes_.push_back(problem_.decide(start_, u.data()).actuation);
            }
            for (Actuation &a : robot.jointPushes(effort))
                pushes_.push_back(std::move(a));
        }
    }

    bool BackOff::stillAt(const LiveState &measured, double tolerance) const
    {
        try
        {
            return placeDeviation(start_, worldStateIn(*scene_, measured)) <= tolerance;
        }
        catch (const Error &)  // an object taken out or put in meanwhile
        {
            return false;
        }
    }

    bool BackOff::accepted(const WorldState &w) const
    {
        return !robotReachesOutside(scene_->scene, *scene_->geometry, w) && checkerOf(problem_).whyInvalid(w).empty();
    }

    bool BackOff::tryNext()
    {
        if (done())
            return false;
        const std::optional<Move> m = simulate(pushes_[next_++]);
        const auto better = [](const Move &a, const Move &b) {
            return a.clear != b.clear ? a.clear : a.steps < b.steps;
        };
        if (m && (!best_ || better(*m, *best_)))
            best_ = m;
        return !done();
    }

    std::optional<BackOff::Move> BackOff::simulate(const Actuation &push) const
    {
        // Every body built (no culling): the start breaks rules, and the push is short.
        PhysicsWorld world(scene_->scene, *scene_->geometry, start_);
        WorldState now;
        unsigned firstAccepted = 0, clear = 0;
        for (unsigned s = 1; s <= maxPushSteps_ && clear == 0; ++s)
        {
            world.run(push, 1);  // a step that ends touching a fixed body stops no sooner: it is read
            world.read(now);
            if (!accepted(now))
                continue;
            if (firstAccepted == 0)
                firstAccepted = s;
            if (fixedClearance(now, clearance_) >= clearance_)
                clear = s;
        }
        if (firstAccepted == 0)
            return std::nullopt;
        Move m{push, clear > 0 ? clear : std::min(maxPushSteps_, firstAccepted + std::max(1u, firstAccepted / 2)), false};
        double ended = 0.0;
        if (!settlesAccepted(push, m.steps, ended))
            return std::nullopt;
        m.clear = ended >= clearance_;
        return m;
    }

    bool BackOff::settlesAccepted(const Actuation &push, unsigned steps, double &clearance) const
    {
        PhysicsWorld world(scene_->scene, *scene_->geometry, start_);
        for (unsigned s = 0; s < steps; ++s)
            world.run(push, 1);  // one at a time: a run stops at a step that ends touching a fixed body
        WorldState now;
        world.read(now);
        if (!accepted(now))
            return false;
        // Idle as the host's robot does while the loop waits: no force, no torques (a control of no
        // effort still gives the bottom of the range, which need not be 0).
        Actuation idle = push;
        idle.force = {0.0, 0.0};
        idle.moment = 0.0;
        std::fill(idle.torques.begin(), idle.torques.end(), 0.0);
        for (unsigned s = 0; s < maxRestSteps_ && fastestBody(now) >= restSpeed_; ++s)
        {
            world.run(idle, 1);
            world.read(now);
            if (!accepted(now))
                return false;
        }
        clearance = fixedClearance(now, clearance_);
        return true;
    }

    double BackOff::fixedClearance(const WorldState &w, double cap) const
    {
        // The same gap the reach bound and the touch rules measure (skins included), by bounding
        // circles first and GJK where they do not answer.
        const RobotModel &robot = problem_.robot();
        const SceneGeometry &g = *scene_->geometry;
        double best = cap;
        for (std::size_t b = 0; b < robot.bodyCount(); ++b)
            if (robot.bodyCollides(b))
                for (std::size_t f = 0; f < scene_->scene.fixed.size(); ++f)
                    best = std::min(best, shapeDistance(robot.bodyShape(b), w.bodies[b].pose, robot.bodyRadius(b),
                                                        g.fixedShape(f), scene_->scene.fixed[f].pose, g.fixedRadius(f),
                                                        best));
        return best;
    }

}  // namespace kpmp
