// The car and the arm: their physics, kinematics, torque mapping and power
// formulas, on hand-made states with hand-computed expectations.
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "robot/arm_robot.hpp"
#include "robot/car_robot.hpp"
#include "robot/disc_robot.hpp"
#include "world/physics_world.hpp"

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

namespace oc = ompl::control;
using namespace kpmp;

namespace
{
    struct Sim
    {
        std::shared_ptr<const LoadedScene> ls;
        std::unique_ptr<Problem> problem;
        WorldState w;

        explicit Sim(const char *scene)
          : ls(loadSceneFile(std::string(KPMP_SOURCE_DIR "/scenes/") + scene))
          , problem(std::make_unique<Problem>(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_PLAIN, 1, 10, 1))
        {
            problem->startState(w);
        }
        /// Propagates `steps` propagation steps from `w` with control `u`.
        void run(std::initializer_list<double> u, int steps)
        {
            const auto &si = problem->si();
            ompl::base::State *s = si->allocState();
            oc::Control *c = si->allocControl();
            std::copy(u.begin(), u.end(), c->as<oc::RealVectorControlSpace::ControlType>()->values);
            problem->space().write(w, s);
            for (int k = 0; k < steps; ++k)
                si->getStatePropagator()->propagate(s, c, si->getPropagationStepSize(), s);
            problem->space().read(s, w);
            si->freeState(s);
            si->freeControl(c);
        }
    };

    double lateralSpeed(const BodyState &b)
    {
        return -std::sin(b.pose.theta) * b.vx + std::cos(b.pose.theta) * b.vy;
    }

    void test_car_drives_straight_under_equal_torques(void **)
    {
        Sim sim("car-push.json");
        const Pose start = sim.w.robot().pose;
        sim.run({0.4, 0.0}, 15);
        const Pose end = sim.w.robot().pose;
        assert_true(end.x - start.x > 0.3);               // it moved forward
        assert_true(std::fabs(end.y - start.y) < 1e-3);   // and straight
        assert_true(std::fabs(end.theta - start.theta) < 1e-3);
    }

    void test_car_turns_under_steering(void **)
    {
        Sim left("car-push.json"), right("car-push.json");
        left.run({0.4, 0.8}, 15);
        right.run({0.4, -0.8}, 15);
        assert_true(left.w.robot().pose.theta > 0.1);   // positive steering turns left
        assert_true(right.w.robot().pose.theta < -0.1);
        assert_true(left.w.robot().pose.y > 3.0 && right.w.robot().pose.y < 3.0);
        assert_true(std::fabs(CarRobot::steerAngle(left.w, 1)) <= 0.5 + 0.02);  // within the steering limit
    }

    void test_tyres_do_not_slide_sideways_at_low_speed(void **)
    {
        Sim sim("car-push.json");
        for (int k = 0; k < 10; ++k)
        {
            sim.run({0.3, k < 5 ? 0.6 : -0.6}, 2);
            assert_true(std::hypot(sim.w.robot().vx, sim.w.robot().vy) < 1.0);
            for (std::size_t t = 1; t <= CarRobot::kTyres; ++t)
            {
                const double speed = std::hypot(sim.w.bodies[t].vx, sim.w.bodies[t].vy);
                // Rear tyres roll; the front ones, steered in parallel, slip a few degrees in turns.
                const double allowed = t >= 3 ? 0.02 : 0.15 * speed + 0.01;
                assert_true(std::fabs(lateralSpeed(sim.w.bodies[t])) < allowed);
            }
        }
    }

    void test_tyres_skid_beyond_their_grip(void **)
    {
        // Shoved sideways at 3 m/s: the grip (0.3 N s per step and tyre) cannot stop it at once.
        Sim sim("car-push.json");
        for (std::size_t b = 0; b <= CarRobot::kTyres; ++b)
            sim.w.bodies[b].vy = 3.0;
        sim.run({0.0, 0.0}, 1);
        assert_true(sim.w.robot().vy > 1.0);
        // A slow sideways drift is caught within a step.
        Sim slow("car-push.json");
        for (std::size_t b = 0; b <= CarRobot::kTyres; ++b)
            slow.w.bodies[b].vy = 0.05;
        slow.run({0.0, 0.0}, 1);
        assert_true(std::fabs(slow.w.robot().vy) < 0.005);
    }

    void test_arm_kinematics_match_finite_differences(void **)
    {
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/arm-push.json");
        const ArmKinematics k(armSpec(ls->scene.robot));
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> angle(-2.0, 2.0);
        for (int trial = 0; trial < 20; ++trial)
        {
            Eigen::VectorXd q(3);
            q << angle(rng), angle(rng), angle(rng);
            const Eigen::MatrixXd j = k.jacobian(q);
            const double h = 1e-6;
            for (int c = 0; c < 3; ++c)
            {
                Eigen::VectorXd qp = q, qm = q;
                qp[c] += h;
                qm[c] -= h;
                const Pose p = k.effector(qp), m = k.effector(qm);
                assert_true(std::fabs((p.x - m.x) / (2 * h) - j(0, c)) < 1e-6);
                assert_true(std::fabs((p.y - m.y) / (2 * h) - j(1, c)) < 1e-6);
                assert_true(std::fabs(std::remainder(p.theta - m.theta, 2 * M_PI) / (2 * h) - j(2, c)) < 1e-6);
            }
        }
        // Forward kinematics by hand: straight out along x, lengths 0.6, 0.5, 0.35, effector 0.1.
        const Pose e = k.effector(Eigen::Vector3d(0.0, 0.0, 0.0));
        assert_true(std::fabs(e.x - 1.5) < 1e-12 && std::fabs(e.y) < 1e-12);
        const Pose up = k.effector(Eigen::Vector3d(M_PI / 2, -M_PI / 2, 0.0));  // up 0.6, then along x
        assert_true(std::fabs(up.x - 0.9) < 1e-12 && std::fabs(up.y - 0.6) < 1e-12);
    }

    void test_joint_torques_are_the_transposed_jacobian_of_the_force(void **)
    {
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/arm-push.json");
        const auto &arm = static_cast<const ArmRobot &>(ls->geometry->robot());
        WorldState w = startWorldState(ls->scene, arm);
        arm.setJoints(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d::Zero(), w);
        // 1 N straight up at the effector (x = 1.5): tau_j = (1.5 - x_j) * 1 N.
        const double u[3] = {M_PI / 2, 0.0, 0.0};
        const Actuation a = arm.actuation(w, {1.0, 1.0}, u);
        assert_int_equal(a.torques.size(), 3);
        assert_true(std::fabs(a.torques[0] - 1.5) < 1e-9);
        assert_true(std::fabs(a.torques[1] - 0.9) < 1e-9);
        assert_true(std::fabs(a.torques[2] - 0.4) < 1e-9);
        // A pure moment of 0.5 N m (the scene's bound) reaches every joint whole.
        const double m[3] = {0.0, 0.0, 1.0};
        const Actuation b = arm.actuation(w, {0.0, 0.0}, m);
        for (double t : b.torques)
            assert_true(std::fabs(t - 0.5) < 1e-9);
    }

    /// `w` after 30 Box2D steps with no force and `torques` zero torques, in a world of every body.
    WorldState idledFrom(const LoadedScene &ls, const WorldState &w, std::size_t torques)
    {
        PhysicsWorld world(ls.scene, *ls.geometry, w);
        Actuation idle;
        idle.torques.assign(torques, 0.0);
        assert_true(world.run(idle, 30) == RunEnd::Completed);
        WorldState after;
        world.read(after);
        return after;
    }

    void test_an_arm_whose_headings_straddle_pi_rests_where_it_stands(void **)
    {
        // Link headings 1.2, 2.7 and 3.3 rad: a state holds the last as -2.98. Built from those wrapped
        // headings, Box2D saw joint 3 at -5.68 rad, far past its stop, and swung the link round by
        // itself (1.2 rad in 0.3 s against the joint's friction, with no torque).
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/arm-push.json");
        const auto &arm = static_cast<const ArmRobot &>(ls->geometry->robot());
        WorldState w = startWorldState(ls->scene, arm);
        const Eigen::Vector3d q0(1.2, 1.5, 0.6);
        arm.setJoints(q0, Eigen::Vector3d::Zero(), w);
        assert_true(w.bodies[2].pose.theta < 0.0);  // wrapped, as a state holds it
        const WorldState after = idledFrom(*ls, w, 3);
        Eigen::VectorXd q, dq;
        arm.joints(after, q, dq);
        for (int j = 0; j < 3; ++j)
            assert_true(std::fabs(q[j] - q0[j]) < 1e-3 && std::fabs(dq[j]) < 1e-3);
    }

    void test_a_car_facing_west_keeps_its_steering(void **)
    {
        // Heading 3.13 rad, steered 0.05: the front tyres stand at 3.18, held as -3.10. Built from
        // those wrapped headings, Box2D saw the steering joint at -6.23 rad, far past its stop.
        std::ifstream file(KPMP_SOURCE_DIR "/scenes/car-push.json");
        std::stringstream text;
        text << file.rdbuf();
        nlohmann::json scene = nlohmann::json::parse(text.str());
        scene["robot"]["start"] = {1.5, 3.0, 3.13};
        scene["robot"]["steer"] = 0.05;
        const auto ls = loadScene(scene.dump(), KPMP_SOURCE_DIR "/scenes");
        const auto &car = static_cast<const CarRobot &>(ls->geometry->robot());
        const WorldState w = startWorldState(ls->scene, car);
        assert_true(w.bodies[1].pose.theta < 0.0);  // wrapped, as a state holds it
        const WorldState after = idledFrom(*ls, w, 5);
        std::vector<double> q, dq;
        car.readJoints(after, q, dq);
        assert_true(std::fabs(q[0] - 0.05) < 1e-3 && std::fabs(dq[0]) < 1e-3);
        assert_true(std::fabs(after.bodies[0].pose.theta - 3.13) < 1e-3);
    }

    void test_power_formulas_on_hand_made_steps(void **)
    {
        {  // disc: f.d / dt = (2, 0).(0.3, 0.1) / 0.1 = 6 W
            const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/holonomic-push.json");
            const RobotModel &disc = ls->geometry->robot();
            WorldState a = startWorldState(ls->scene, disc), b = a;
            b.bodies[0].pose.x += 0.3;
            b.bodies[0].pose.y += 0.1;
            Actuation f;
            f.force = {2.0, 0.0};
            assert_true(std::fabs(disc.stepPower(a, b, f, 0.1) - 6.0) < 1e-12);
            f.force = {-2.0, 0.0};  // braking: the motor spends |f.d| too
            assert_true(std::fabs(disc.stepPower(a, b, f, 0.1) - 6.0) < 1e-12);
        }
        {  // car: 4 tyres x 1 N m x (mean 2 m/s / 0.05 m) + 2 x 0.5 N m x (0.1 rad / 0.1 s) = 161 W
            const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/car-push.json");
            const RobotModel &car = ls->geometry->robot();
            WorldState a = startWorldState(ls->scene, car), b = a;
            for (std::size_t t = 1; t <= 4; ++t)
            {
                a.bodies[t].vx = 1.0;
                b.bodies[t].vx = 3.0;
            }
            for (std::size_t t = 1; t <= 2; ++t)  // the front tyres steer 0.1 rad, still rolling at 3 m/s
            {
                b.bodies[t].pose.theta += 0.1;
                b.bodies[t].vx = 3.0 * std::cos(0.1);
                b.bodies[t].vy = 3.0 * std::sin(0.1);
            }
            Actuation tau;
            tau.torques = {1.0, 1.0, 1.0, 1.0, 0.5};
            assert_true(std::fabs(car.stepPower(a, b, tau, 0.1) - 161.0) < 1e-9);
            tau.torques = {-1.0, -1.0, -1.0, -1.0, -0.5};  // braking and steering back: the same |tau . omega|
            assert_true(std::fabs(car.stepPower(a, b, tau, 0.1) - 161.0) < 1e-9);
        }
        {  // arm: |tau| (1, 2, 3) . |mean joint speeds| (2, 1, 0) = 4 W, one motor braking or not
            const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/arm-push.json");
            const auto &arm = static_cast<const ArmRobot &>(ls->geometry->robot());
            WorldState a = startWorldState(ls->scene, arm), b = a;
            const Eigen::Vector3d q(0.3, 0.2, 0.1);
            arm.setJoints(q, Eigen::Vector3d(1.0, 0.0, 0.0), a);
            arm.setJoints(q, Eigen::Vector3d(3.0, 2.0, 0.0), b);
            Actuation tau;
            tau.torques = {1.0, 2.0, 3.0};
            assert_true(std::fabs(arm.stepPower(a, b, tau, 0.1) - 4.0) < 1e-9);
            tau.torques = {1.0, -2.0, 3.0};
            assert_true(std::fabs(arm.stepPower(a, b, tau, 0.1) - 4.0) < 1e-9);
        }
    }

    void test_yellow_box_is_constrained_while_the_green_one_blocks_it(void **)
    {
        const auto ls = loadSceneFile(KPMP_SOURCE_DIR "/scenes/arm-push.json");
        const Reasoner &reasoner = *ls->reasoner;
        WorldState w = startWorldState(ls->scene, ls->geometry->robot());
        // Declared free; the green box beside it switches off its regions along x.
        assert_int_equal(ls->knowledge.objects[0].objectClass, KPMP_OBJECT_FREE);
        RegionActivity a = reasoner.regions(w, 0);
        assert_true(a.constrained);
        for (std::size_t r = 0; r < a.active.size(); ++r)
            assert_int_equal(a.active[r] != 0, std::fabs(ls->knowledge.objects[0].regions[r].normal.y) > 0.5);
        // Green box moved away: free again.
        w.object(1).pose.x = 1.4;
        w.object(1).pose.y = 1.4;
        a = reasoner.regions(w, 0);
        assert_false(a.constrained);
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_car_drives_straight_under_equal_torques),
        cmocka_unit_test(test_car_turns_under_steering),
        cmocka_unit_test(test_tyres_do_not_slide_sideways_at_low_speed),
        cmocka_unit_test(test_tyres_skid_beyond_their_grip),
        cmocka_unit_test(test_arm_kinematics_match_finite_differences),
        cmocka_unit_test(test_joint_torques_are_the_transposed_jacobian_of_the_force),
        cmocka_unit_test(test_an_arm_whose_headings_straddle_pi_rests_where_it_stands),
        cmocka_unit_test(test_a_car_facing_west_keeps_its_steering),
        cmocka_unit_test(test_power_formulas_on_hand_made_steps),
        cmocka_unit_test(test_yellow_box_is_constrained_while_the_green_one_blocks_it),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
