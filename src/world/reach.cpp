#include "world/reach.hpp"

#include <algorithm>
#include <cmath>

#include "physics/shapes.hpp"

namespace kpmp
{
    namespace
    {
        /// Box2D's polygon skin on both bodies, and the scene's contact gap.
        double margin(const Scene &scene)
        {
            return 2.0 * 0.01 + scene.physics.contactTolerance;
        }

        double centreGap(const Pose &a, double ra, const Pose &b, double rb)
        {
            const double dx = a.x - b.x, dy = a.y - b.y;
            return std::sqrt(dx * dx + dy * dy) - ra - rb;  // on the hot path: no hypot
        }
    }  // namespace

    void objectsOffRest(const RestIndex &rest, const WorldState &state, std::vector<std::size_t> &out)
    {
        out.clear();
        for (std::size_t i = 0; i < state.objectCount(); ++i)
            if (!rest.holds(i, state.object(i)))
                out.push_back(i);
    }

    void objectsOffScene(const RestIndex &rest, const WorldState &state, std::vector<std::size_t> &out)
    {
        out.clear();
        for (std::size_t i = 0; i < state.objectCount(); ++i)
            if (!rest.atScenePose(i, state.object(i)))
                out.push_back(i);
    }

    void bodiesInReach(const Scene &scene, const SceneGeometry &geometry, const WorldState &state, double seconds,
                       const Actuation &a, SimulatedBodies &out, KnownObjects known, Reach reachKind)
    {
        const std::size_t n = scene.movable.size(), nf = scene.fixed.size();
        out.fixed.assign(nf, 1);
        out.culled = 0;
        out.rest = nullptr;
        out.offScene = nullptr;
        out.mayBeOffRest.clear();
        out.likely = false;
        // The per-object marks are cleared where the last call set them, not over every object:
        // among a thousand objects a propagation sets a handful.
        out.objects.reset(n);
        out.moved.reset(n);
        out.simulatedList.clear();
        if (!scene.physics.culling)
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                out.objects.set(i, 1);
                out.simulatedList.push_back(i);
            }
            return;
        }
        const RestIndex &rest = geometry.rest();
        out.rest = &rest;
        const double m = margin(scene);
        // Scratch, reused: this runs on every propagation. References taken once, so the hot loops
        // do not look the thread-local storage up again.
        thread_local std::vector<double> speedStore;
        thread_local IndexMarks<double> budgetStore(-1.0);
        thread_local IndexMarks<char> doneStore, offSceneMaskStore;
        thread_local std::vector<std::pair<double, std::size_t>> heapStore;
        thread_local std::vector<std::size_t> inPlayStore, offRestStore, offSceneStore;
        std::vector<double> &speed = speedStore;
        IndexMarks<double> &budget = budgetStore;
        IndexMarks<char> &done = doneStore, &moved = out.moved;
        std::vector<b2AABB> &boxes = out.boxes;
        // Boxes are computed where asked for (the objects that moved: all of them).
        boxes.resize(n);
        out.boxStamp.resize(n);
        if (++out.stamp == 0)
        {
            std::fill(out.boxStamp.begin(), out.boxStamp.end(), 0u);
            out.stamp = 1;
        }
        const auto boxOf = [&](std::size_t i) -> const b2AABB & {
            if (out.boxStamp[i] != out.stamp)
            {
                boxes[i] = shapeBox(geometry.movableShape(i), state.object(i).pose);
                out.boxStamp[i] = out.stamp;
            }
            return boxes[i];
        };

        // The objects the rest index does not hold (off their scene poses, or moving), and the
        // fastest point of any object: an object the index holds is at rest.
        speed.resize(n);
        double fastest = 0.0;
        const std::vector<std::size_t> *offRest = known.offRest;
        if (!offRest)
        {
            objectsOffRest(rest, state, offRestStore);
            offRest = &offRestStore;
        }
        for (std::size_t i : *offRest)
            moved.set(i, 1);
        const std::vector<std::size_t> &movedList = moved.marked();  // *offRest's objects, in its order
        for (std::size_t i : movedList)
        {
            const BodyState &o = state.object(i);
            boxOf(i);
            speed[i] = std::sqrt(o.vx * o.vx + o.vy * o.vy) + std::fabs(o.w) * geometry.movableRadius(i);
            fastest = std::max(fastest, speed[i]);
        }
        RobotModel::Sweep robot = geometry.robot().sweep(state, seconds, fastest, a);
        if (reachKind == Reach::Likely && robot.likelyTravel < robot.travel)
        {
            robot.travel = robot.likelyTravel;
            out.likely = true;
        }
        const Pose robotAt{robot.centre.x, robot.centre.y, 0.0};

        // budget[i]: how far any point of object i may move during the step (< 0:
        // it cannot be touched). The robot stays within its radius of a centre that moves at most
        // robot.centreTravel, so only an object within that of its circle can be touched; its
        // points move at most robot.travel (a turning chassis' rim farther than its centre);
        // once one has closed the gap, the point it pushes moves no farther, and
        // the object's other points at most its speed factor times that (spin
        // from an off-centre push); a moving object may also coast as far as
        // its speed takes it. Only an object the robot can touch, or one that
        // moves, can have a budget: the others keep -1.
        // -1 where not given (IndexMarks: a use cut short by an exception leaves nothing behind).
        budget.reset(n);
        const auto fromRobot = [&](std::size_t i) {
            const double coast = moved[i] ? speed[i] * seconds : 0.0;
            const double gap =
                std::max(0.0, centreGap(state.object(i).pose, geometry.movableRadius(i), robotAt, robot.radius) - m);
            const double pushed =
                gap <= robot.centreTravel ? geometry.movableSpeedFactor(i) * (robot.travel - gap) : -1.0;
            budget.set(i, coast > 0.0 ? std::max(pushed, 0.0) + coast : pushed);
        };
        // An object the robot can touch has a point within twice its radius and the rest of
        // the reach of the robot's centre: its box meets this square about it (with room for the
        // boxes' float rounding).
        const float reach =
            static_cast<float>(robot.radius + robot.centreTravel + m + 2.0 * rest.largestRadius() + 1e-3);
        b2AABB near;
        near.lowerBound.Set(static_cast<float>(robot.centre.x) - reach, static_cast<float>(robot.centre.y) - reach);
        near.upperBound.Set(static_cast<float>(robot.centre.x) + reach, static_cast<float>(robot.centre.y) + reach);
        rest.grid().near(near, 0.0f, 0, [&](std::size_t i) {
            if (!moved[i])
                fromRobot(i);
        });
        for (std::size_t i : movedList)
            fromRobot(i);

        // Bodies pressed into each other (or into a fixed body) deeper than
        // Box2D's slop move without any velocity: its position solver pushes
        // them apart, by at most the depth. Only bodies whose boxes (skins
        // included) overlap can be pressed: for two objects the index holds, a pair of its
        // (their grown boxes overlap); for one that moved, what the index finds near it, and
        // the others that moved.
        const auto press = [&](std::size_t i, double d) {
            if (d > 0.0)
                budget.set(i, std::max(budget[i], d));
        };
        const auto pressedPair = [&](std::size_t i, std::size_t j) {  // i < j
            if (!b2TestOverlap(boxOf(i), boxOf(j)))
                return;
            const double d = pressedDepth(geometry.movableShape(i), state.object(i).pose, geometry.movableRadius(i),
                                          geometry.movableShape(j), state.object(j).pose, geometry.movableRadius(j));
            press(i, d);
            press(j, d);
        };
        const auto pressedOnFixed = [&](std::size_t i, std::size_t f) {
            if (b2TestOverlap(boxOf(i), geometry.fixedBox(f)))
                press(i, pressedDepth(geometry.movableShape(i), state.object(i).pose, geometry.movableRadius(i),
                                      geometry.fixedShape(f), scene.fixed[f].pose, geometry.fixedRadius(f)));
        };
        // The pairs of objects at rest exactly at their scene poses were measured at load
        // (RestIndex::pressedAtRest); the index's pairs of an object a little off its pose (at
        // rest within the slack) are measured again, from its side.
        const std::vector<std::size_t> *offScenePtr = known.offScene;
        if (!offScenePtr)
        {
            objectsOffScene(rest, state, offSceneStore);
            offScenePtr = &offSceneStore;
        }
        const std::vector<std::size_t> &offScene = *offScenePtr;
        IndexMarks<char> &isOffScene = offSceneMaskStore;
        isOffScene.reset(n);
        for (std::size_t i : offScene)
            isOffScene.set(i, 1);
        for (const RestIndex::Pressed &p : rest.pressedAtRest())
            if (!isOffScene[p.i] && !isOffScene[p.j])
            {
                press(p.i, p.depth);
                press(p.j, p.depth);
            }
        for (const RestIndex::Pressed &p : rest.pressedOnFixedAtRest())
            if (!isOffScene[p.i])
                press(p.i, p.depth);
        for (std::size_t i : offScene)
        {
            if (moved[i])
                continue;
            for (const std::uint32_t *j = rest.neighboursBegin(i); j != rest.neighboursEnd(i); ++j)
                if (!moved[*j] && !(isOffScene[*j] && *j < i))  // a pair of two such: from the first's side
                    pressedPair(std::min<std::size_t>(i, *j), std::max<std::size_t>(i, *j));
            for (const std::uint32_t *f = rest.fixedNeighboursBegin(i); f != rest.fixedNeighboursEnd(i); ++f)
                pressedOnFixed(i, *f);
        }
        for (std::size_t k = 0; k < movedList.size(); ++k)
        {
            // Not a structured binding: the lambda below captures `i` (C++17 forbids that).
            const std::size_t i = movedList[k];
            rest.grid().near(boxOf(i), 0.0f, 0, [&](std::size_t j) {
                if (!moved[j])
                    pressedPair(std::min(i, j), std::max(i, j));
            });
            for (std::size_t l = k + 1; l < movedList.size(); ++l)
                pressedPair(i, movedList[l]);
            for (std::size_t f = 0; f < nf; ++f)
                pressedOnFixed(i, f);
        }

        // Pass budgets on along object-object gaps, largest budget first (as in
        // Dijkstra's shortest paths, with a heap): each object in play is expanded once, and the
        // order among equal budgets does not change the budgets it ends with. An
        // object pushed by another gets no spin factor: compounded along a row of
        // boxes it put every box in play (a factor of 2.7 per link), and what a
        // chain's spin adds is caught by the miss check (docs/architecture.md).
        const double tol = scene.physics.contactTolerance;
        done.reset(n);
        std::vector<std::pair<double, std::size_t>> &heap = heapStore;
        heap.clear();
        // Every object given a budget (the heap's order is the pairs' own, whatever the order they
        // come in).
        for (std::size_t i : budget.marked())
            if (budget[i] >= 0.0)
                heap.emplace_back(budget[i], i);
        std::make_heap(heap.begin(), heap.end());
        std::vector<std::size_t> &inPlay = inPlayStore;
        inPlay.clear();
        while (!heap.empty())
        {
            std::pop_heap(heap.begin(), heap.end());
            // Not a structured binding: a lambda below captures `i` (C++17 forbids that).
            const double b = heap.back().first;
            const std::size_t i = heap.back().second;
            heap.pop_back();
            if (done[i] || b != budget[i])
                continue;  // expanded already, or raised since this entry
            done.set(i, 1);
            inPlay.push_back(i);
            const auto passOn = [&](std::size_t j) {
                if (done[j] || budget[j] >= budget[i])
                    return;
                // The shape distance counts Box2D's skins already: only the contact gap is added.
                const double g = std::max(
                    0.0, shapeDistance(geometry.movableShape(i), state.object(i).pose, geometry.movableRadius(i),
                                       geometry.movableShape(j), state.object(j).pose, geometry.movableRadius(j),
                                       budget[i] + m) -
                             tol);
                if (g <= budget[i] && budget[i] - g > budget[j])
                {
                    budget.set(j, budget[i] - g);
                    heap.emplace_back(budget[j], j);
                    std::push_heap(heap.begin(), heap.end());
                }
            };
            // A neighbour whose box lies farther than the budget (and the margins) cannot be
            // reached: its shapes lie farther still.
            rest.grid().near(boxOf(i), static_cast<float>(budget[i] + m), 0, [&](std::size_t j) {
                if (!moved[j])
                    passOn(j);
            });
            for (std::size_t j : movedList)
                passOn(j);
        }
        // Every object with a budget was expanded once (inPlay); the others are left out.
        out.simulatedList = inPlay;
        std::sort(out.simulatedList.begin(), out.simulatedList.end());
        for (std::size_t i : out.simulatedList)
            out.objects.set(i, 1);
        out.culled += n - inPlay.size();
        out.mayBeOffRest = out.simulatedList;
        for (std::size_t i : movedList)
            if (!out.objects[i])
                out.mayBeOffRest.push_back(i);
        std::sort(out.mayBeOffRest.begin(), out.mayBeOffRest.end());
        out.offScene = &offScene;
        for (std::size_t f = 0; f < nf; ++f)
        {
            const Pose &p = scene.fixed[f].pose;
            bool reached = centreGap(p, geometry.fixedRadius(f), robotAt, robot.radius) <= robot.centreTravel + m;
            for (std::size_t k = 0; k < inPlay.size() && !reached; ++k)
            {
                const std::size_t i = inPlay[k];
                reached = centreGap(p, geometry.fixedRadius(f), state.object(i).pose, geometry.movableRadius(i)) <=
                          budget[i] + m;
            }
            out.fixed[f] = reached;
            out.culled += !reached;
        }
    }
}  // namespace kpmp
