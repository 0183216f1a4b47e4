// The families of `kpmp generate`: where each lays its robot, boxes, crates, places and walls.
#include <algorithm>
#include <cmath>

#include "generate/generate_layout.hpp"

namespace cli::generate
{
    /// A box of the clutter: turned at random, 0.3 to 0.5 m, 0.5 to 1.5 kg.
    static Box randomBox(Stream &rng, double x, double y)
    {
        return {x, y, rng.uniform(-M_PI, M_PI), rng.uniform(0.3, 0.5), rng.uniform(0.5, 1.5)};
    }

    /// Boxes anywhere in the corridor between x = 2.5 and 10.5 (longer for more than 40 boxes),
    /// clear of the start and goal.
    bool corridor(Stream &rng, int n, Layout &l)
    {
        // 8 m of clutter up to 40 boxes; beyond, the corridor grows longer, 30 boxes to 8 m.
        const double clutter = n <= 40 ? 8.0 : 8.0 * n / 30.0;
        l = {clutter + 5.0, 4.0, 1.0, 2.0, clutter + 4.0, 2.0, {}, {}, {}, {}};
        for (int i = 0, tries = 0; i < n; ++tries)
        {
            if (tries > std::max(20000, 500 * n))
                return false;
            const Box b =
                randomBox(rng, rng.uniform(2.5, 2.5 + clutter), rng.uniform(kWall + 0.3, l.height - kWall - 0.3));
            // Inside the walls as it is turned (a long corridor's many boxes find the walls;
            // the scene check would refuse one across them).
            const double reach = 0.5 * b.size * (std::fabs(std::cos(b.theta)) + std::fabs(std::sin(b.theta)));
            const bool inside = std::fabs(b.y - 0.5 * l.height) + reach <= 0.5 * l.height - kWall;
            if (inside && clear(l.boxes, b, kGap))
                l.boxes.push_back(b), ++i;
        }
        return true;
    }

    /// Rings of boxes around the goal in the middle of a square room.
    bool goalRing(Stream &rng, int n, Layout &l)
    {
        const double side = 10.0;
        l = {side, side, 1.0, 1.0, 0.5 * side, 0.5 * side, {}, {}, {}, {}};
        const double first = 0.9, spacing = 0.75;
        for (int ring = 0, placed = 0; placed < n; ++ring)
        {
            const double r = first + spacing * ring;
            if (r > 0.5 * side - kWall - 0.5)
                return false;
            const int slots = static_cast<int>(std::floor(2.0 * M_PI * r / 0.65));
            const double offset = rng.uniform(0.0, 2.0 * M_PI);
            for (int k = 0; k < slots && placed < n; ++k)
            {
                const double a = offset + 2.0 * M_PI * k / slots;
                const Box b = randomBox(rng, l.goalX + r * std::cos(a) + rng.uniform(-0.05, 0.05),
                                        l.goalY + r * std::sin(a) + rng.uniform(-0.05, 0.05));
                if (clear(l.boxes, b, kGap))
                    l.boxes.push_back(b), ++placed;
            }
        }
        return true;
    }

    /// Far enough from every place that a box there leaves the place free.
    static bool clearOfPlaces(const Layout &l, const Box &b)
    {
        for (const auto &p : l.places)
            if (std::hypot(p[0] - b.x, p[1] - b.y) < kPlaceTolerance + b.size * M_SQRT1_2 + 0.1)
                return false;
        return true;
    }

    /// A box clear of the robot's start footprint, the crates and the other boxes, in the room.
    static bool scatterBoxes(Stream &rng, int n, Layout &l)
    {
        for (int i = 0, tries = 0; i < n; ++tries)
        {
            if (tries > 50000)
                return false;
            const Box b = randomBox(rng, rng.uniform(kWall + 0.4, l.width - kWall - 0.4),
                                    rng.uniform(kWall + 0.4, l.height - kWall - 0.4));
            if (std::hypot(b.x - l.startX, b.y - l.startY) < 0.6 + b.size || !clear(l.crates, b, kGap) ||
                !clear(l.boxes, b, kGap) || !clearOfPlaces(l, b))
                continue;
            l.boxes.push_back(b), ++i;
        }
        return true;
    }

    /// A square room whose side grows with the number of bodies in it (about 1.5 m^2 each).
    static double roomSide(int bodies)
    {
        return std::ceil(2.0 * std::max(6.0, std::sqrt(1.5 * (bodies + 6)))) / 2.0;
    }

    /// One crate to push onto a place across the room, among n boxes.
    bool relocate(Stream &rng, int n, Layout &l)
    {
        const double side = roomSide(n + 1);
        l = {side, side, 1.0, 1.0, 0.0, 0.0, {}, {}, {}, {}};
        for (int tries = 0;; ++tries)
        {
            if (tries > 10000)
                return false;
            const Box crate{rng.uniform(1.5, side - 1.0), rng.uniform(1.5, side - 1.0), rng.uniform(-M_PI, M_PI),
                            kCrateSize, kCrateMass};
            const std::array<double, 2> place{rng.uniform(1.0, side - 1.0), rng.uniform(1.0, side - 1.0)};
            if (std::hypot(place[0] - crate.x, place[1] - crate.y) < 0.4 * side ||
                std::hypot(place[0] - l.startX, place[1] - l.startY) < 1.0)
                continue;
            l.crates = {crate};
            l.places = {place};
            break;
        }
        return scatterBoxes(rng, n, l);
    }

    /// K crates in the west of the room to K places in a row along its east wall, among clutter.
    bool sort(Stream &rng, int k, int clutter, Layout &l)
    {
        const double side = roomSide(2 * k + clutter);
        l = {side, side, 1.0, 1.0, 0.0, 0.0, {}, {}, {}, {}};
        for (int i = 0; i < k; ++i)
            l.places.push_back({side - 1.0, side * (i + 1.0) / (k + 1.0)});
        for (int i = 0, tries = 0; i < k; ++tries)
        {
            if (tries > 20000)
                return false;
            const Box c{rng.uniform(1.5, 0.6 * side), rng.uniform(1.0, side - 1.0), rng.uniform(-M_PI, M_PI),
                        kCrateSize, kCrateMass};
            if (std::hypot(c.x - l.startX, c.y - l.startY) < 1.0 || !clear(l.crates, c, 0.3))
                continue;
            l.crates.push_back(c), ++i;
        }
        return scatterBoxes(rng, clutter, l);
    }

    /// A room 8 m by 5 m split at x = 4 by a wall with a doorway; in it a 0.4 m box turned at
    /// random, the doorway as wide as the box is across it (its extent along y) and 2 to 6 cm
    /// more; the robot west of the wall, its goal east; n boxes of clutter on either side.
    bool gap(Stream &rng, int n, Layout &l)
    {
        l = {8.0, 5.0, 1.0, 2.5, 7.0, 2.5, {}, {}, {}, {}};
        const double theta = rng.uniform(-M_PI, M_PI), doorY = rng.uniform(1.6, 3.4);
        const double across = kCrateSize * (std::fabs(std::cos(theta)) + std::fabs(std::sin(theta)));
        const double half = 0.5 * (across + rng.uniform(0.02, 0.06));
        const double wallX = 4.0, lowTop = doorY - half, highBottom = doorY + half;
        l.walls.push_back({kWall, lowTop - kWall, wallX, 0.5 * (kWall + lowTop)});
        l.walls.push_back({kWall, l.height - kWall - highBottom, wallX, 0.5 * (highBottom + l.height - kWall)});
        l.boxes.push_back({wallX, doorY, theta, kCrateSize, kCrateMass});
        for (int i = 0, tries = 0; i < n; ++tries)
        {
            if (tries > 50000)
                return false;
            const Box b = randomBox(rng, rng.uniform(kWall + 0.4, l.width - kWall - 0.4),
                                    rng.uniform(kWall + 0.4, l.height - kWall - 0.4));
            if (std::fabs(b.x - wallX) < 0.5 * kWall + b.size * M_SQRT1_2 + kGap ||
                std::hypot(b.x - l.startX, b.y - l.startY) < 0.6 + b.size ||
                std::hypot(b.x - l.goalX, b.y - l.goalY) < 0.5 + b.size || !clear(l.boxes, b, kGap))
                continue;
            l.boxes.push_back(b), ++i;
        }
        return true;
    }

    /// The arm of scenes/arm-push.json at (1.8, 0.45) in a 3.6 m by 2.2 m room, its links as
    /// there, at their start angles (1.3, 0.5, 0.5 rad): the points its links join at, base first.
    constexpr double kArmBaseX = 1.8, kArmBaseY = 0.45, kArmLinks[3] = {0.6, 0.5, 0.35},
                     kArmStart[3] = {1.3, 0.5, 0.5}, kArmEffector = 0.1;

    /// Distance from (x, y) to the segment from a to b.
    static double segmentDistance(double x, double y, const std::array<double, 2> &a, const std::array<double, 2> &b)
    {
        const double dx = b[0] - a[0], dy = b[1] - a[1];
        const double t = std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        return std::hypot(x - a[0] - t * dx, y - a[1] - t * dy);
    }

    /// A box at distance `r` from the arm's base, at angle `phi` from +x.
    static std::array<double, 2> aroundBase(double r, double phi)
    {
        return {kArmBaseX + r * std::cos(phi), kArmBaseY + r * std::sin(phi)};
    }

    /// The arm, a crate (0.2 m, 0.5 kg, as arm-push's green box) within its reach to push to a
    /// goal 0.35 to 0.9 m away, also within reach, and n small boxes (0.1 to 0.18 m, 0.2 to
    /// 0.5 kg) strewn in the half ring the arm sweeps, clear of its links at the start, of the
    /// crate and of the goal.
    bool armClutter(Stream &rng, int n, Layout &l)
    {
        l = {3.6, 2.2, kArmBaseX, kArmBaseY, 0.0, 0.0, {}, {}, {}, {}};
        l.objectGoalTolerance = 0.06;  // arm-push's
        std::vector<std::array<double, 2>> joints{{kArmBaseX, kArmBaseY}};
        double angle = 0.0;
        for (int k = 0; k < 3; ++k)
        {
            angle += kArmStart[k];
            const double reach = kArmLinks[k] + (k == 2 ? kArmEffector : 0.0);
            joints.push_back({joints.back()[0] + reach * std::cos(angle), joints.back()[1] + reach * std::sin(angle)});
        }
        const auto clearOfArm = [&](double x, double y, double radius) {
            for (std::size_t k = 0; k + 1 < joints.size(); ++k)
                if (segmentDistance(x, y, joints[k], joints[k + 1]) < radius + 0.08)
                    return false;
            return true;
        };
        const auto inRoom = [&](double x, double y, double radius) {
            return x - radius > kWall + 0.05 && x + radius < l.width - kWall - 0.05 && y - radius > kWall + 0.05 &&
                   y + radius < l.height - kWall - 0.05;
        };
        for (int tries = 0;; ++tries)
        {
            if (tries > 10000)
                return false;
            const auto c = aroundBase(rng.uniform(0.7, 1.2), rng.uniform(0.1 * M_PI, 0.9 * M_PI));
            const auto g = aroundBase(rng.uniform(0.6, 1.25), rng.uniform(0.1 * M_PI, 0.9 * M_PI));
            const Box crate{c[0], c[1], rng.uniform(-M_PI, M_PI), 0.2, 0.5};
            const double apart = std::hypot(g[0] - c[0], g[1] - c[1]);
            if (apart < 0.35 || apart > 0.9 || !inRoom(c[0], c[1], 0.15) || !inRoom(g[0], g[1], 0.15) ||
                !clearOfArm(c[0], c[1], 0.15) || !clearOfArm(g[0], g[1], 0.15))
                continue;
            l.crates = {crate};
            l.goalX = g[0], l.goalY = g[1];
            break;
        }
        for (int i = 0, tries = 0; i < n; ++tries)
        {
            if (tries > std::max(20000, 500 * n))
                return false;
            const auto p = aroundBase(rng.uniform(0.35, 1.45), rng.uniform(0.02 * M_PI, 0.98 * M_PI));
            const Box b{p[0], p[1], rng.uniform(-M_PI, M_PI), rng.uniform(0.1, 0.18), rng.uniform(0.2, 0.5)};
            const double radius = b.size * M_SQRT1_2;
            if (!inRoom(b.x, b.y, radius) || !clearOfArm(b.x, b.y, radius) || !clear(l.crates, b, kGap) ||
                std::hypot(b.x - l.goalX, b.y - l.goalY) < 0.1 + radius + 0.05 || !clear(l.boxes, b, kGap))
                continue;
            l.boxes.push_back(b), ++i;
        }
        return true;
    }

    /// --shapes mixed: the layout's clutter (not its crates, not the gap's doorway box) turned
    /// into boxes, circles and regular pentagons or hexagons, a third each, drawn from a stream
    /// of their own, so the layout is the one `--shapes boxes` gives.
    void mixShapes(std::uint64_t seed, Layout &l, bool keepFirst)
    {
        Stream rng = Stream::independent(seed ^ 0x5348415045ull);  // "SHAPE"
        for (std::size_t i = keepFirst ? 1 : 0; i < l.boxes.size(); ++i)
        {
            const double pick = rng.uniform(0.0, 3.0);
            Box &b = l.boxes[i];
            b.kind = pick < 1.0 ? Kind::Box : pick < 2.0 ? Kind::Circle : Kind::Polygon;
            b.sides = rng.uniform(0.0, 1.0) < 0.5 ? 5 : 6;
        }
    }
}  // namespace cli::generate
