// The holonomic pushing scene on the stack the paper's implementation stood
// on (OMPL with ODE, through OMPL's OpenDE extension) beside kpmp's Box2D
// kernel, with the same scene, planner (KPIECE1, plain mode), control range
// and time budget, measured in one run. Prints the time per physics step, the
// time to solve and the success rate of both, and their ratios.
//
// usage: ode_baseline SCENE.json [RUNS] [TIME_LIMIT_S]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <ode/ode.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/extensions/ode/OpenDESimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "kpmp/kpmp.h"
#include "loading/loaded_scene.hpp"
#include "robot/disc_robot.hpp"
#include "planning/problem.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;
using Clock = std::chrono::steady_clock;

namespace
{
    constexpr double kWallHeight = 0.6, kRobotHeight = 0.2;

    /// The scene rebuilt in ODE: a ground plane, walls as static boxes, the
    /// robot a sphere, the cubes boxes, floor friction by contact friction.
    class PushEnvironment : public oc::OpenDEEnvironment
    {
    public:
        PushEnvironment(const kpmp::Scene &scene, double forceMax) : scene_(scene), forceMax_(forceMax)
        {
            world_ = dWorldCreate();
            dWorldSetGravity(world_, 0, 0, -scene.physics.gravity);
            space_ = dHashSpaceCreate(nullptr);
            ground_ = dCreatePlane(space_, 0, 0, 1, 0);
            for (const kpmp::FixedObject &f : scene.fixed)
            {
                dGeomID g = dCreateBox(space_, f.shape.width, f.shape.depth, kWallHeight);
                dGeomSetPosition(g, f.pose.x, f.pose.y, 0.5 * kWallHeight);
                walls_.push_back(g);
            }
            const kpmp::Robot &r = scene.robot;
            robot_ = addBody(dCreateSphere(space_, r.radius), r.mass, r.start.x, r.start.y, r.radius, true);
            for (const kpmp::MovableObject &m : scene.movable)
                cubes_.push_back(addBody(dCreateBox(space_, m.shape.width, m.shape.depth, m.shape.width), m.mass,
                                         m.pose.x, m.pose.y, 0.5 * m.shape.width, false));
            collisionSpaces_.push_back(space_);
            stepSize_ = scene.physics.timeStep;
            // The same control durations as the Box2D problem: 1 to 10 propagation steps of 0.1 s.
            minControlSteps_ = static_cast<unsigned>(scene.planner.minControlSteps * scene.physics.stepsPerPropagation);
            maxControlSteps_ = static_cast<unsigned>(scene.planner.maxControlSteps * scene.physics.stepsPerPropagation);
            maxContacts_ = 4;
        }
        ~PushEnvironment() override
        {
            dSpaceDestroy(space_);
            dWorldDestroy(world_);
        }

        // Controls as in kpmp: a direction and a normalised magnitude of the plain range.
        unsigned int getControlDimension() const override
        {
            return 2;
        }
        void getControlBounds(std::vector<double> &lower, std::vector<double> &upper) const override
        {
            lower = {-M_PI, 0.0};
            upper = {M_PI, 1.0};
        }
        void applyControl(const double *u) const override
        {
            const double f = u[1] * forceMax_;
            dBodyAddForce(robot_, f * std::cos(u[0]), f * std::sin(u[0]), 0.0);
        }
        bool isValidCollision(dGeomID a, dGeomID b, const dContact &) const override
        {
            // Touching a wall is invalid for the robot, as in kpmp's plain mode.
            const bool robot = dGeomGetBody(a) == robot_ || dGeomGetBody(b) == robot_;
            const bool wall = std::find(walls_.begin(), walls_.end(), a) != walls_.end() ||
                              std::find(walls_.begin(), walls_.end(), b) != walls_.end();
            return !(robot && wall);
        }
        void setupContact(dGeomID a, dGeomID b, dContact &c) const override
        {
            c.surface.mode = dContactApprox1 | dContactSoftCFM;
            c.surface.soft_cfm = 1e-4;
            const dGeomID other = a == ground_ ? b : b == ground_ ? a : nullptr;
            if (other == nullptr)
                c.surface.mu = 0.5;  // body against body, as the Box2D fixtures
            else if (dGeomGetBody(other) == robot_)
                c.surface.mu = scene_.robot.groundFriction;
            else
                c.surface.mu = scene_.movable.empty() ? 0.5 : scene_.movable[0].groundFriction;
        }
        dBodyID robot() const
        {
            return robot_;
        }

    private:
        dBodyID addBody(dGeomID g, double mass, double x, double y, double z, bool sphere)
        {
            dBodyID b = dBodyCreate(world_);
            dMass m;
            if (sphere)
                dMassSetSphereTotal(&m, mass, scene_.robot.radius);
            else
            {
                dReal len[3];
                dGeomBoxGetLengths(g, len);
                dMassSetBoxTotal(&m, mass, len[0], len[1], len[2]);
            }
            dBodySetMass(b, &m);
            dGeomSetBody(g, b);
            dBodySetPosition(b, x, y, z);
            stateBodies_.push_back(b);
            return b;
        }
        const kpmp::Scene &scene_;
        double forceMax_;
        dSpaceID space_;
        dGeomID ground_;
        std::vector<dGeomID> walls_;
        dBodyID robot_;
        std::vector<dBodyID> cubes_;
    };

    class RobotXY : public ob::ProjectionEvaluator
    {
    public:
        RobotXY(const ob::StateSpace *space, double cell) : ob::ProjectionEvaluator(space), cell_(cell)
        {
        }
        unsigned int getDimension() const override
        {
            return 2;
        }
        void defaultCellSizes() override
        {
            cellSizes_.assign(2, cell_);
        }
        void project(const ob::State *s, Eigen::Ref<Eigen::VectorXd> p) const override
        {
            const double *pos = s->as<oc::OpenDEStateSpace::StateType>()->getBodyPosition(0);
            p[0] = pos[0];
            p[1] = pos[1];
        }

    private:
        double cell_;
    };

    class PushSpace : public oc::OpenDEStateSpace
    {
    public:
        PushSpace(const oc::OpenDEEnvironmentPtr &env, double cell) : oc::OpenDEStateSpace(env), cell_(cell)
        {
        }
        void registerProjections() override
        {
            registerDefaultProjection(std::make_shared<RobotXY>(this, cell_));
        }

    private:
        double cell_;
    };

    class RobotGoal : public ob::GoalRegion
    {
    public:
        RobotGoal(const ob::SpaceInformationPtr &si, kpmp::Vec2 g, double tol) : ob::GoalRegion(si), g_(g)
        {
            threshold_ = tol;
        }
        double distanceGoal(const ob::State *s) const override
        {
            const double *p = s->as<oc::OpenDEStateSpace::StateType>()->getBodyPosition(0);
            return std::hypot(p[0] - g_.x, p[1] - g_.y);
        }

    private:
        kpmp::Vec2 g_;
    };

    double median(std::vector<double> v)
    {
        if (v.empty())
            return NAN;
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }

    struct StackResult
    {
        double stepMicros = 0.0;
        std::vector<double> solveTimes;  ///< of solved runs
        int solved = 0, runs = 0;
    };

    std::unique_ptr<oc::OpenDESimpleSetup> makeOde(const kpmp::LoadedScene &ls, double forceMax)
    {
        const kpmp::Scene &s = ls.scene;
        auto env = std::make_shared<PushEnvironment>(s, forceMax);
        const double cell = std::max(s.workspace.max.x - s.workspace.min.x, s.workspace.max.y - s.workspace.min.y) / 24.0;
        auto space = std::make_shared<PushSpace>(env, cell);
        auto ss = std::make_unique<oc::OpenDESimpleSetup>(space);
        ob::RealVectorBounds vol(3);
        vol.setLow(0, s.workspace.min.x);
        vol.setHigh(0, s.workspace.max.x);
        vol.setLow(1, s.workspace.min.y);
        vol.setHigh(1, s.workspace.max.y);
        vol.setLow(2, -1.0);
        vol.setHigh(2, 2.0);
        space->setVolumeBounds(vol);
        ob::RealVectorBounds vel(3);
        vel.setLow(-s.physics.maxLinearSpeed);
        vel.setHigh(s.physics.maxLinearSpeed);
        space->setLinearVelocityBounds(vel);
        vel.setLow(-s.physics.maxAngularSpeed);
        vel.setHigh(s.physics.maxAngularSpeed);
        space->setAngularVelocityBounds(vel);
        ss->setGoal(std::make_shared<RobotGoal>(ss->getSpaceInformation(), s.goal.position, s.goal.tolerance));
        ss->setPlanner(std::make_shared<oc::KPIECE1>(ss->getSpaceInformation()));
        ss->setup();
        return ss;
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::fprintf(stderr, "usage: %s SCENE.json [RUNS] [TIME_LIMIT_S]\n", argv[0]);
        return 2;
    }
    const int runs = argc > 2 ? std::atoi(argv[2]) : 10;
    const double timeLimit = argc > 3 ? std::atof(argv[3]) : 20.0;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    dInitODE2(0);
    const auto ls = kpmp::loadSceneFile(argv[1]);
    if (ls->scene.robot.kind != &kpmp::discKind())
    {
        std::fprintf(stderr, "ode_baseline: the ODE rebuild covers the holonomic disc scene only\n");
        return 2;
    }
    kpmp::Problem box2d(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 10, 1);
    const double forceMax = kpmp::baselineRange(ls->scene, ls->reasoner->knowledge(), KPMP_MODE_PLAIN).max;
    const int substeps = ls->scene.physics.stepsPerPropagation;

    // 1. Cost of one physics step of 1/60 s, the robot pushing the first cube.
    StackResult b, o;
    {
        constexpr int kCalls = 4000;
        kpmp::WorldState w;
        box2d.startState(w);
        w.bodies[0].pose.x = ls->scene.movable[0].pose.x - 0.5 * ls->scene.movable[0].shape.width - ls->scene.robot.radius;
        w.bodies[0].pose.y = ls->scene.movable[0].pose.y;
        const auto &si = box2d.si();
        ob::State *s = si->allocState(), *r = si->allocState();
        box2d.space().write(w, s);
        oc::Control *c = si->allocControl();
        double *u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
        u[0] = 0.0;
        u[1] = 0.6;
        std::vector<double> samples;
        for (int rep = 0; rep < 5; ++rep)
        {
            const auto t0 = Clock::now();
            for (int i = 0; i < kCalls; ++i)
                si->getStatePropagator()->propagate(s, c, si->getPropagationStepSize(), r);
            samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / kCalls / substeps);
        }
        b.stepMicros = median(samples);

        auto ode = makeOde(*ls, forceMax);
        const auto &osi = ode->getSpaceInformation();
        ob::State *os = osi->allocState(), *orr = osi->allocState();
        auto env = std::static_pointer_cast<PushEnvironment>(ode->getEnvironment());
        dBodySetPosition(env->robot(), w.bodies[0].pose.x, w.bodies[0].pose.y, ls->scene.robot.radius);
        osi->getStateSpace()->as<oc::OpenDEStateSpace>()->readState(os);
        oc::Control *oc_ = osi->allocControl();
        double *ou = oc_->as<oc::RealVectorControlSpace::ControlType>()->values;
        ou[0] = 0.0;
        ou[1] = 0.6;
        samples.clear();
        for (int rep = 0; rep < 5; ++rep)
        {
            const auto t0 = Clock::now();
            for (int i = 0; i < kCalls; ++i)
                osi->getStatePropagator()->propagate(os, oc_, osi->getPropagationStepSize(), orr);
            samples.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / kCalls);
        }
        o.stepMicros = median(samples);
        osi->freeState(os);
        osi->freeState(orr);
        osi->freeControl(oc_);
        si->freeState(s);
        si->freeState(r);
        si->freeControl(c);
    }

    // 2. Time to solve and success rate, runs interleaved so both see the same machine load.
    kpmp_scene *scene = nullptr;
    if (kpmp_scene_load_file(&scene, argv[1]) != KPMP_OK)
    {
        std::fprintf(stderr, "%s\n", kpmp_last_error());
        return 2;
    }
    for (int run = 0; run < runs; ++run)
    {
        const uint32_t seed = static_cast<uint32_t>(run + 1);
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        def.planner = "kpiece";
        def.mode = KPMP_MODE_PLAIN;
        def.seed = seed;
        def.time_limit_s = timeLimit;
        kpmp_planner *p = nullptr;
        kpmp_solution *sol = nullptr;
        if (kpmp_planner_create(&p, scene, &def) == KPMP_OK && kpmp_planner_solve(p, &sol) == KPMP_OK)
        {
            kpmp_metrics m;
            m.struct_size = sizeof m;
            kpmp_solution_metrics(sol, &m);
            ++b.runs;
            if (m.exact)
            {
                ++b.solved;
                b.solveTimes.push_back(m.planning_time_s);
            }
        }
        kpmp_solution_destroy(sol);
        kpmp_planner_destroy(p);

        ompl::RNG::setSeed(seed);
        auto ode = makeOde(*ls, forceMax);
        const auto t0 = Clock::now();
        const ob::PlannerStatus st = ode->solve(timeLimit);
        const double t = std::chrono::duration<double>(Clock::now() - t0).count();
        ++o.runs;
        if (st == ob::PlannerStatus::EXACT_SOLUTION)
        {
            ++o.solved;
            o.solveTimes.push_back(t);
        }
        std::fprintf(stderr, "\rode_baseline: %d/%d runs", run + 1, runs);
    }
    std::fprintf(stderr, "\n");
    kpmp_scene_destroy(scene);
    dCloseODE();

    std::printf("scene %s, KPIECE1 plain mode, %d runs, %.0f s limit\n", ls->scene.name.c_str(), runs, timeLimit);
    std::printf("| stack | us per physics step (1/60 s) | solved | median time to solve, s |\n|---|---|---|---|\n");
    std::printf("| kpmp (Box2D 2.4.1) | %.2f | %d/%d | %.3f |\n", b.stepMicros, b.solved, b.runs, median(b.solveTimes));
    std::printf("| OMPL OpenDE (ODE 0.16) | %.2f | %d/%d | %.3f |\n", o.stepMicros, o.solved, o.runs, median(o.solveTimes));
    std::printf("ratios ODE / kpmp: per step %.2f, time to solve %.2f\n", o.stepMicros / b.stepMicros,
                median(o.solveTimes) / median(b.solveTimes));
    return 0;
}
