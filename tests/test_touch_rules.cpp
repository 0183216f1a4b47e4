// The touch rules against Box2D itself. Random propagations, with the disc, the
// car and the arm, among the bundled scenes' objects and among rods, boxes, a
// hexagon and a circle (clutter_fixtures.hpp), are each simulated a second time in a full world that
// reports every contact Box2D acts on: for every Box2D step, the robot-object
// contacts it solved with an impulse, or pressed apart through their skins. A
// propagation the search accepts (no rule broken part-way, a valid end) must not
// hold one such push that the rules, asked about the state Box2D solved it in,
// did not allow: a touch from an active mRegion (or a stable corner push) by the tool, or by
// an arm's link under reasoning.link_pushes, each judged on its own contact.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "loading/loaded_scene.hpp"
#include "planning/problem.hpp"
#include "planning/step.hpp"
#include "planning/validity_checker.hpp"
#include "world/physics_world.hpp"

#include "clutter_fixtures.hpp"
#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    /// Box2D's own account of one run: the pushes between a robot body and an object it
    /// made, each judged by the rules on the state it was computed from.
    class PushWitness : public b2ContactListener
    {
    public:
        PushWitness(const Problem &problem, PhysicsWorld &world) : problem_(problem), world_(world)
        {
            world.box2d().SetContactListener(this);
        }

        /// Pushes the rules did not allow, all pushes seen, and those by a robot body other than the tool.
        std::size_t unjudged = 0, pushes = 0, linkPushes = 0;
        std::string first;  ///< what the first unjudged push was

    private:
        /// The robot body and object of a contact, or false when it is not robot-object.
        bool pair(b2Contact *c, std::size_t &body, std::size_t &object) const
        {
            const uintptr_t a = c->GetFixtureA()->GetBody()->GetUserData().pointer;
            const uintptr_t b = c->GetFixtureB()->GetBody()->GetUserData().pointer;
            const auto robotBody = [&](const b2Body *x, std::size_t &out) {
                const std::vector<b2Body *> &all = world_.bodies();
                for (std::size_t k = 0; k < problem_.geometry().robot().bodyCount(); ++k)
                    if (all[k] == x)
                        return out = k, true;
                return false;
            };
            if ((b & kTagBits) == kObjectBodyTag && robotBody(c->GetFixtureA()->GetBody(), body))
                return object = b >> 2, true;
            if ((a & kTagBits) == kObjectBodyTag && robotBody(c->GetFixtureB()->GetBody(), body))
                return object = a >> 2, true;
            return false;
        }

        // Called in the step's collision pass, before the solver: the bodies stand where
        // Box2D computes the contact from.
        void PreSolve(b2Contact *c, const b2Manifold *) override
        {
            std::size_t body = 0, object = 0;
            if (!pair(c, body, object))
                return;
            world_.read(now_);
            const bool tool = body == problem_.geometry().robot().toolBody();
            const Reasoner::Touch verdict =
                tool ? problem_.reasoner().touch(now_, object) : problem_.reasoner().bodyTouch(now_, body, object);
            const bool allowed =
                verdict == Reasoner::Touch::Allowed && (tool || problem_.reasoner().knowledge().settings.linkPushes);
            b2WorldManifold wm;
            c->GetWorldManifold(&wm);
            bool pressed = false;
            for (int i = 0; i < c->GetManifold()->pointCount; ++i)
                pressed = pressed || wm.separations[i] < -b2_linearSlop;
            judged_.push_back({c, allowed, pressed, body, object, static_cast<int>(verdict)});
        }

        void PostSolve(b2Contact *c, const b2ContactImpulse *impulse) override
        {
            for (const Judged &j : judged_)
                if (j.contact == c)
                {
                    bool pushed = j.pressed;
                    for (int i = 0; i < impulse->count; ++i)
                        pushed = pushed || impulse->normalImpulses[i] > 0.0f;
                    if (!pushed)
                        return;
                    ++pushes;
                    linkPushes += j.body != problem_.geometry().robot().toolBody();
                    if (!j.allowed && unjudged++ == 0)
                        first = "robot body " + std::to_string(j.body) + " pushed '" +
                                problem_.scene().movable[j.object].name + "' (the rules said " +
                                std::to_string(j.verdict) + (j.pressed ? ", through the skins)" : ")");
                    return;
                }
        }

        struct Judged
        {
            b2Contact *contact;
            bool allowed, pressed;
            std::size_t body, object;
            int verdict;  ///< Reasoner::Touch
        };
        const Problem &problem_;
        PhysicsWorld &world_;
        WorldState now_;
        std::vector<Judged> judged_;

    public:
        void nextStep()
        {
            judged_.clear();
        }
    };

    struct Counts
    {
        std::size_t cases = 0, accepted = 0, pushes = 0, unjudged = 0;
        std::size_t linkPushes = 0;  ///< pushes by an arm's link in accepted propagations
        std::string first;
    };

    /// `cases` random propagations in κ mode from random tool placements within `spread` of a
    /// random object, 20 propagations a placement.
    void walk(const std::shared_ptr<const LoadedScene> &ls, double spread, std::size_t cases, Counts &c)
    {
        Problem problem(ls->scene, *ls->geometry, *ls->reasoner, KPMP_MODE_KAPPA, 1, 10, 1);
        const auto *checker = static_cast<const PhysicsValidityChecker *>(problem.si()->getStateValidityChecker().get());
        const RobotModel &robot = ls->geometry->robot();
        const ompl::base::RealVectorBounds bounds = robot.controlBounds();
        const unsigned dims = problem.controlDimension();
        std::uint64_t lcg = 0x2545F4914F6CDD1Dull ^ ls->scene.name.size() ^ (ls->scene.movable.size() << 8);
        const auto next = [&lcg] {
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(lcg >> 11) / 9007199254740992.0;
        };
        const int boxSteps = ls->scene.physics.stepsPerPropagation;
        const std::size_t n = ls->scene.movable.size();
        WorldState w, to;
        int left = 0;
        for (std::size_t k = 0; k < cases;)
        {
            if (left == 0)
            {
                problem.startState(w);
                const Pose &o = w.object(static_cast<std::size_t>(next() * n) % n).pose;
                robot.placeTool(w, {o.x + spread * (2 * next() - 1), o.y + spread * (2 * next() - 1)},
                                2 * M_PI * next());
                if (robot.rotates() || w.robotBodies == 1)
                {
                    const double v = 2.0 * next(), h = 2 * M_PI * next();
                    w.bodies[w.tool].vx = v * std::cos(h);
                    w.bodies[w.tool].vy = v * std::sin(h);
                }
                problem.space().settle(w);
                if (!checker->whyInvalid(w).empty())
                    continue;
                left = 20;
            }
            double u[kMaxControlDimension];
            for (unsigned d = 0; d < dims; ++d)
                u[d] = d < bounds.low.size() ? bounds.low[d] + (bounds.high[d] - bounds.low[d]) * next() : next();
            const StepOutcome out = step(problem, w, u, boxSteps, to, {true});
            const bool accepted = !out.forbiddenOnTheWay && checker->whyInvalid(to).empty();
            ++k;
            ++c.cases;
            --left;
            // The same propagation again, in a full world that reports what Box2D does.
            {
                PhysicsWorld world(ls->scene, *ls->geometry, w);
                PushWitness witness(problem, world);
                const int steps = boxSteps * out.decision.hold;
                for (int s = 0; s < steps; ++s)
                {
                    witness.nextStep();
                    if (world.run(out.decision.actuation, 1, nullptr, problem.stepRule()) != RunEnd::Completed)
                        break;
                }
                c.pushes += witness.pushes;
                if (accepted)
                    c.linkPushes += witness.linkPushes;
                if (accepted && witness.unjudged > 0)
                {
                    if (c.unjudged == 0)
                        c.first = ls->scene.name + ": " + witness.first;
                    c.unjudged += 1;
                }
            }
            if (!accepted)
            {
                left = 0;
                continue;
            }
            ++c.accepted;
            w = to;
        }
    }

    constexpr std::size_t kCases = 20000;

    /// `linkPushesAtLeast`: the arm's links push too, in accepted propagations (reasoning.link_pushes).
    void expectEveryPushJudged(const Counts &c, std::size_t pushesAtLeast, std::size_t linkPushesAtLeast = 0)
    {
        print_message("%zu propagations, %zu accepted, %zu Box2D pushes (%zu by a link, accepted), %zu accepted with "
                      "an unjudged push\n",
                      c.cases, c.accepted, c.pushes, c.linkPushes, c.unjudged);
        if (c.unjudged > 0)
            fail_msg("%s", c.first.c_str());
        assert_true(c.cases >= kCases);
        assert_true(c.pushes >= pushesAtLeast);  // the walks do push things
        assert_true(c.linkPushes >= linkPushesAtLeast);
    }

    void test_every_push_of_the_bundled_scenes_is_judged(void **)
    {
        for (const char *name : {"holonomic-push", "car-push", "arm-push"})
        {
            Counts c;
            walk(loadSceneFile(std::string(KPMP_SOURCE_DIR) + "/scenes/" + name + ".json"), 0.5, kCases, c);
            print_message("%s: ", name);
            expectEveryPushJudged(c, 500, std::string(name) == "arm-push" ? 100 : 0);
        }
    }

    void test_every_push_among_rods_and_clutter_is_judged(void **)
    {
        using namespace clutter;
        const std::pair<std::string, std::shared_ptr<const LoadedScene>> scenes[] = {
            {"disc among rods", loadScene(scene("disc-rods", kDisc, kRoom, 6, 4), ".")},
            {"car among clutter", loadScene(scene("car-clutter", kCar, kRoom, 6, 4), ".")},
            {"arm among rods", loadScene(scene("arm-rods", kArm, kArmRoom, 0.1, 1.1), ".")},
        };
        for (const auto &[name, ls] : scenes)
        {
            Counts c;
            walk(ls, 0.6, kCases, c);
            print_message("%s: ", name.c_str());
            expectEveryPushJudged(c, 500, name == "arm among rods" ? 100 : 0);
        }
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_every_push_of_the_bundled_scenes_is_judged),
        cmocka_unit_test(test_every_push_among_rods_and_clutter_is_judged),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
