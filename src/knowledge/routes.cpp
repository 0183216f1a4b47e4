#include "knowledge/routes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "physics/shapes.hpp"

namespace kpmp
{
    namespace
    {
        /// Cells across the object's narrowest half-width: fine enough to find a doorway it fits through.
        constexpr double kCellsPerClearance = 4.0;
        constexpr double kSmallestCell = 0.02, kLargestCell = 0.25;  // m
        /// At most this many cells (a large generated workspace gets coarser cells instead).
        constexpr double kMaxCells = 250000.0;
        /// A cell where the object's centre fits but its narrowest half-width would touch a body
        /// costs this much more to cross: the route keeps off walls where it can, but a doorway
        /// only the object's narrow side fits through stays open. Between that and the object's
        /// reach (its farthest point from its centre: it fits there only turned the right way) the
        /// cost falls linearly to 1, so where there is room the route keeps the object clear of
        /// walls whatever its heading; a push seldom keeps a box's heading.
        constexpr float kTightCost = 4.0f;
        constexpr float kClosed = std::numeric_limits<float>::infinity();

        /// The bodies that do not move, as shapes and poses.
        using Obstacle = RouteObstacle;

        std::vector<Obstacle> obstaclesOf(const Scene &scene, const SceneGeometry &geometry,
                                          const ManipulationKnowledge &km)
        {
            std::vector<Obstacle> out;
            const auto add = [&](const b2Shape &shape, const Pose &pose, double radius) {
                Obstacle o{&shape, pose, radius, {}};
                shape.ComputeAABB(&o.box, toB2Transform(pose), 0);
                out.push_back(o);
            };
            for (std::size_t i = 0; i < scene.fixed.size(); ++i)
                add(geometry.fixedShape(i), scene.fixed[i].pose, geometry.fixedRadius(i));
            for (std::size_t i = 0; i < scene.movable.size(); ++i)
                if (!km.objects[i].manipulatable())
                    add(geometry.movableShape(i), scene.movable[i].pose, geometry.movableRadius(i));
            return out;
        }
    }  // namespace

    Routes::Routes(const Scene &scene, const SceneGeometry &geometry, const ManipulationKnowledge &km)
    {
        const bool tool = km.settings.toolRoute == 1 && scene.goal.forTool && scene.goal.objectIndex < 0;
        // With objects to place and no goal of its own, the tool's errand is the object it places
        // next: its way there, to where that object starts.
        const bool approach = km.settings.toolRoute == 1 && !scene.goal.forTool && !scene.goal.place.empty();
        if (scene.goal.place.empty() && !tool)
            return;
        const Workspace &ws = scene.workspace;
        const auto clearanceOf = [&](const PlaceGoal &p) {
            const ObjectKnowledge &o = km.objects[static_cast<std::size_t>(p.objectIndex)];
            return 0.5 * std::min(o.width, o.depth);
        };
        // The tool keeps its reach (its farthest point from its centre) clear of what does not
        // move: a disc's radius, a chassis' half-diagonal, the room it sweeps turning on the spot.
        // A car cannot squeeze past a box lengthwise where it could not turn.
        const double toolClearance = geometry.robotRadius();
        double smallest = tool || approach ? toolClearance : std::numeric_limits<double>::infinity();
        for (const PlaceGoal &p : scene.goal.place)
            smallest = std::min(smallest, clearanceOf(p));
        const double area = (ws.max.x - ws.min.x) * (ws.max.y - ws.min.y);
        cell_ = std::clamp(smallest / kCellsPerClearance, kSmallestCell, kLargestCell);
        cell_ = std::max(cell_, std::sqrt(area / kMaxCells));
        origin_ = ws.min;
        columns_ = static_cast<std::size_t>(std::max(1.0, std::ceil((ws.max.x - ws.min.x) / cell_)));
        rows_ = static_cast<std::size_t>(std::max(1.0, std::ceil((ws.max.y - ws.min.y) / cell_)));
        const std::vector<Obstacle> obstacles = obstaclesOf(scene, geometry, km);

        for (const PlaceGoal &p : scene.goal.place)
        {
            const double clearance = clearanceOf(p);
            const double reach = std::max(geometry.movableRadius(static_cast<std::size_t>(p.objectIndex)), clearance);
            fields_.push_back(field(ws, obstacles, {}, p.position, p.tolerance, 0.0, clearance, reach));
        }
        if (!tool && !approach)
            return;
        // The tool's way crosses an object it may push at a cost: dearer than a tight gap by as much
        // again as the object's friction is of the robot's free-space force. Where there is room the
        // way goes round; where the object fills the way, through it.
        const auto costlyBut = [&](int spared) {
            Costly costly;
            for (std::size_t i = 0; i < scene.movable.size(); ++i)
                if (km.objects[i].manipulatable() && static_cast<int>(i) != spared)
                {
                    Obstacle o{&geometry.movableShape(i), scene.movable[i].pose, geometry.movableRadius(i), {}};
                    o.shape->ComputeAABB(&o.box, toB2Transform(o.pose), 0);
                    costly.bodies.push_back(o);
                    const double friction = km.objects[i].pushForce / std::max(km.robot.forceMax, 1e-9);
                    costly.cost.push_back(static_cast<float>(1.0 + kTightCost * (1.0 + friction)));
                }
            return costly;
        };
        if (tool)
        {
            tool_ = field(ws, obstacles, costlyBut(-1), scene.goal.position, scene.goal.tolerance, toolClearance,
                          toolClearance, toolClearance);
            hasTool_ = true;
            return;
        }
        // To an object to place: its cells within the tool's reach of its bounding circle are the
        // target (the tool touches it there), and it costs nothing to stand beside.
        for (const PlaceGoal &p : scene.goal.place)
        {
            const std::size_t i = static_cast<std::size_t>(p.objectIndex);
            const Pose &o = scene.movable[i].pose;
            approach_.push_back(field(ws, obstacles, costlyBut(p.objectIndex), {o.x, o.y},
                                      geometry.movableRadius(i) + toolClearance, toolClearance, toolClearance,
                                      toolClearance));
        }
    }

    Routes::Field Routes::field(const Workspace &ws, const std::vector<Obstacle> &obstacles, const Costly &costly,
                                Vec2 target, double tolerance, double closed, double clearance, double reach) const
    {
        const std::size_t cells = columns_ * rows_;
        // What it costs the centre to cross each cell, from the gap between the cell's
        // centre and the nearest body that does not move (or the workspace's edge).
        const auto costOf = [&](double gap) {
            if (gap <= closed)
                return kClosed;
            if (gap < clearance)
                return kTightCost;
            if (gap >= reach || reach <= clearance)
                return 1.0f;
            return static_cast<float>(1.0 + (kTightCost - 1.0) * (reach - gap) / (reach - clearance));
        };
        std::vector<float> gaps(cells, std::numeric_limits<float>::infinity());
        for (std::size_t c = 0; c < cells; ++c)
        {
            const Vec2 at = centreOf(c);
            gaps[c] = static_cast<float>(std::min({at.x - ws.min.x, ws.max.x - at.x, at.y - ws.min.y, ws.max.y - at.y}));
        }
        b2CircleShape probe;
        probe.m_radius = 0.0f;
        const auto index = [&](double v, double lo, std::size_t n) {
            return static_cast<std::size_t>(std::clamp(std::floor((v - lo) / cell_), 0.0, double(n - 1)));
        };
        const auto near = [&](const Obstacle &o, double within, const auto &visit) {
            const std::size_t c0 = index(o.box.lowerBound.x - within, origin_.x, columns_);
            const std::size_t c1 = index(o.box.upperBound.x + within, origin_.x, columns_);
            const std::size_t r0 = index(o.box.lowerBound.y - within, origin_.y, rows_);
            const std::size_t r1 = index(o.box.upperBound.y + within, origin_.y, rows_);
            for (std::size_t r = r0; r <= r1; ++r)
                for (std::size_t c = c0; c <= c1; ++c)
                {
                    const std::size_t at = r * columns_ + c;
                    const Vec2 centre = centreOf(at);
                    visit(at, shapeDistance(probe, {centre.x, centre.y, 0.0}, 0.0, *o.shape, o.pose, o.radius,
                                            within + cell_));
                }
        };
        for (const Obstacle &o : obstacles)
            near(o, reach, [&](std::size_t at, double gap) {
                if (gaps[at] > 0.0f)
                    gaps[at] = std::min(gaps[at], static_cast<float>(gap));
            });
        std::vector<float> cost(cells);
        for (std::size_t c = 0; c < cells; ++c)
            cost[c] = costOf(gaps[c]);
        // A costly body's cost holds where the centre would overlap it.
        for (std::size_t k = 0; k < costly.bodies.size(); ++k)
            near(costly.bodies[k], clearance, [&](std::size_t at, double gap) {
                if (gap < clearance && std::isfinite(cost[at]))
                    cost[at] = std::max(cost[at], costly.cost[k]);
            });

        // Dijkstra from the cells of the target outwards, 8-connected.
        Field f;
        f.place = target;
        f.lookahead = std::max(2.0 * cell_, 2.0 * clearance);
        f.metres.assign(cells, std::numeric_limits<float>::infinity());
        using Entry = std::pair<float, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        for (std::size_t c = 0; c < cells; ++c)
        {
            const Vec2 at = centreOf(c);
            const double d = std::hypot(at.x - target.x, at.y - target.y);
            if (std::isfinite(cost[c]) && d <= std::max(tolerance, cell_))
            {
                f.metres[c] = static_cast<float>(d);
                open.push({f.metres[c], c});
            }
        }
        const float straight = static_cast<float>(cell_), diagonal = static_cast<float>(cell_ * std::sqrt(2.0));
        while (!open.empty())
        {
            const auto [d, c] = open.top();
            open.pop();
            if (d > f.metres[c])
                continue;
            const long row = static_cast<long>(c / columns_), col = static_cast<long>(c % columns_);
            for (long dr = -1; dr <= 1; ++dr)
                for (long dc = -1; dc <= 1; ++dc)
                {
                    const long nr = row + dr, nc = col + dc;
                    if ((dr == 0 && dc == 0) || nr < 0 || nc < 0 || nr >= static_cast<long>(rows_) ||
                        nc >= static_cast<long>(columns_))
                        continue;
                    const std::size_t n = static_cast<std::size_t>(nr) * columns_ + static_cast<std::size_t>(nc);
                    if (!std::isfinite(cost[n]))
                        continue;
                    const float step = (dr != 0 && dc != 0 ? diagonal : straight) * cost[n];
                    if (d + step < f.metres[n])
                    {
                        f.metres[n] = d + step;
                        open.push({f.metres[n], n});
                    }
                }
        }
        return f;
    }

    std::size_t Routes::cellOf(Vec2 p) const
    {
        const double c = std::clamp(std::floor((p.x - origin_.x) / cell_), 0.0, double(columns_ - 1));
        const double r = std::clamp(std::floor((p.y - origin_.y) / cell_), 0.0, double(rows_ - 1));
        return static_cast<std::size_t>(r) * columns_ + static_cast<std::size_t>(c);
    }

    Vec2 Routes::centreOf(std::size_t cell) const
    {
        return {origin_.x + (static_cast<double>(cell % columns_) + 0.5) * cell_,
                origin_.y + (static_cast<double>(cell / columns_) + 0.5) * cell_};
    }

    double Routes::distance(std::size_t k, Vec2 p) const
    {
        const Field &f = fields_[k];
        // The nearest of the four cell centres around p that has a way, plus the step to it:
        // continuous across cells, and finite wherever a neighbour is.
        const double gx = (p.x - origin_.x) / cell_ - 0.5, gy = (p.y - origin_.y) / cell_ - 0.5;
        const double c0 = std::floor(gx), r0 = std::floor(gy);
        double best = std::numeric_limits<double>::infinity(), weights = 0.0, sum = 0.0;
        for (int dr = 0; dr <= 1; ++dr)
            for (int dc = 0; dc <= 1; ++dc)
            {
                const double c = std::clamp(c0 + dc, 0.0, double(columns_ - 1));
                const double r = std::clamp(r0 + dr, 0.0, double(rows_ - 1));
                const std::size_t cell = static_cast<std::size_t>(r) * columns_ + static_cast<std::size_t>(c);
                const double v = f.metres[cell];
                if (!std::isfinite(v))
                    continue;
                const Vec2 centre = centreOf(cell);
                best = std::min(best, v + std::hypot(p.x - centre.x, p.y - centre.y));
                // Bilinear weight of this corner.
                const double w = (dc ? gx - c0 : 1.0 - (gx - c0)) * (dr ? gy - r0 : 1.0 - (gy - r0));
                weights += w;
                sum += w * v;
            }
        const double straight = std::hypot(p.x - f.place.x, p.y - f.place.y);
        if (!std::isfinite(best))
            return straight;
        // Between four finite corners the bilinear value; beside a closed cell the nearest way.
        const double value = weights > 0.999 ? sum / weights : best;
        return std::max(value, straight);
    }

    Vec2 Routes::way(std::size_t k, Vec2 p) const
    {
        return wayIn(fields_[k], p);
    }

    Vec2 Routes::wayIn(const Field &f, Vec2 p) const
    {
        const auto towards = [&](Vec2 to) {
            const Vec2 d = to - p;
            const double n = length(d);
            return n > 1e-9 ? (1.0 / n) * d : Vec2{0.0, 0.0};
        };
        std::size_t at = cellOf(p);
        if (!std::isfinite(f.metres[at]))
            return towards(f.place);
        // Down the route, cell by cell, until lookahead metres from p.
        const int steps = static_cast<int>(std::ceil(f.lookahead / cell_)) + 1;
        for (int s = 0; s < steps; ++s)
        {
            const long row = static_cast<long>(at / columns_), col = static_cast<long>(at % columns_);
            std::size_t next = at;
            for (long dr = -1; dr <= 1; ++dr)
                for (long dc = -1; dc <= 1; ++dc)
                {
                    const long nr = row + dr, nc = col + dc;
                    if (nr < 0 || nc < 0 || nr >= static_cast<long>(rows_) || nc >= static_cast<long>(columns_))
                        continue;
                    const std::size_t n = static_cast<std::size_t>(nr) * columns_ + static_cast<std::size_t>(nc);
                    if (f.metres[n] < f.metres[next])
                        next = n;
                }
            if (next == at)
                return towards(f.place);  // at the bottom: the place's own cells
            at = next;
            if (length(centreOf(at) - p) >= f.lookahead)
                break;
        }
        if (f.metres[at] <= std::hypot(centreOf(at).x - f.place.x, centreOf(at).y - f.place.y) + 1e-6)
            return towards(f.place);  // the rest of the way is straight
        return towards(centreOf(at));
    }
}  // namespace kpmp
