#include "knowledge/manipulation_knowledge.hpp"

#include <algorithm>
#include <cmath>

#include "robot/robot_kind.hpp"

namespace kpmp
{
    namespace
    {
        // A face counts as an end of a permitted axis when its normal is
        // within about 25 degrees of it; opposite faces within about 18.
        constexpr double kAxisAlignment = 0.9;
        constexpr double kOppositeAlignment = -0.95;
        constexpr int kCircleSectors = 4;

        /// One region per polygon edge: the edge swept outward by `depth`.
        std::vector<MRegion> faceRegions(const std::vector<Vec2> &outline, double depth)
        {
            std::vector<MRegion> regions;
            const std::size_t n = outline.size();
            for (std::size_t i = 0; i < n; ++i)
            {
                const Vec2 a = outline[i], b = outline[(i + 1) % n];
                const Vec2 e = b - a;
                const Vec2 normal = (1.0 / length(e)) * Vec2{e.y, -e.x};  // outward for a CCW outline
                MRegion r;
                r.face = static_cast<int>(i);
                r.normal = normal;
                r.polygon = {a, a + depth * normal, b + depth * normal, b};  // counter-clockwise
                regions.push_back(std::move(r));
            }
            return regions;
        }

        /// A circle has four sectors, each a pie slice reaching `depth` past its rim.
        std::vector<MRegion> sectorRegions(double radius, double depth)
        {
            std::vector<MRegion> regions;
            const double reach = (radius + depth) / std::cos(M_PI / 8.0);  // polygon encloses the arc
            for (int k = 0; k < kCircleSectors; ++k)
            {
                const double mid = k * M_PI / 2.0;
                MRegion r;
                r.face = k;
                r.sector = true;
                r.normal = {std::cos(mid), std::sin(mid)};
                r.polygon.push_back({0.0, 0.0});
                for (int j = 0; j < 3; ++j)
                {
                    const double a = mid - M_PI / 4.0 + j * M_PI / 4.0;
                    r.polygon.push_back({reach * std::cos(a), reach * std::sin(a)});
                }
                regions.push_back(std::move(r));
            }
            return regions;
        }

        bool alongAxis(Vec2 normal, MotionAxis axis)
        {
            const Vec2 a = axis == MotionAxis::X ? Vec2{1.0, 0.0} : Vec2{0.0, 1.0};
            return std::fabs(dot(normal, a)) >= kAxisAlignment;
        }

        void linkOpposites(std::vector<MRegion> &regions)
        {
            for (std::size_t i = 0; i < regions.size(); ++i)
            {
                double best = kOppositeAlignment;
                for (std::size_t j = 0; j < regions.size(); ++j)
                {
                    const double d = dot(regions[i].normal, regions[j].normal);
                    if (j != i && d <= best)
                    {
                        best = d;
                        regions[i].opposite = static_cast<int>(j);
                    }
                }
            }
        }

    }  // namespace

    ManipulationKnowledge inferManipulationKnowledge(const Scene &scene, double toolRadius)
    {
        ManipulationKnowledge km;
        km.ontology = scene.ontologyPath;
        km.alpha = scene.reasoning.alpha;
        km.settings = scene.reasoning;
        // The tool's route, unless the scene or its ontology says: for a tool that turns on the
        // spot, whose grid route's turns it can follow (a car needs room to turn; an arm's goal
        // is reached through its joints). Never under the paper rule.
        if (km.settings.toolRoute < 0)
            km.settings.toolRoute = scene.robot.kind && scene.robot.kind->turnsOnTheSpot ? 1 : 0;
        if (km.settings.approachOnly < 0)
            km.settings.approachOnly = scene.robot.kind && scene.robot.kind->approachOnly ? 1 : 0;
        if (!km.settings.chainPushes)
        {
            km.settings.toolRoute = 0;
            km.settings.approachOnly = 0;  // the paper's C_int: wherever the tool stands in a region
            km.settings.vertexPushes = 0;  // the paper's face regions alone
            km.settings.linkPushes = 0;    // the paper's regions are the tool's
        }
        const double contact = scene.physics.contactTolerance;
        // Deep enough to hold the tool touching the face, with room to approach.
        km.regionDepth = isUnset(scene.reasoning.regionDepth) ? 2.0 * toolRadius + 2.0 * contact
                                                              : scene.reasoning.regionDepth;
        const Robot &r = scene.robot;
        km.robot = {r.forceMin, r.forceMax, r.maxForce, r.maxSpeed, isUnset(r.mass) ? 0.0 : r.mass, toolRadius};

        for (const MovableObject &m : scene.movable)
        {
            ObjectKnowledge o;
            o.name = m.name;
            o.mass = m.mass;
            o.groundFriction = m.groundFriction;
            o.pushForce = m.groundFriction * m.mass * scene.physics.gravity;
            o.axis = m.axis;
            if (m.shape.type == ShapeType::Circle)
                o.width = o.depth = 2.0 * m.shape.radius;
            else
            {
                double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
                for (const Vec2 &v : m.shape.outline())
                {
                    lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x);
                    lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
                }
                o.width = hi_x - lo_x;
                o.depth = hi_y - lo_y;
            }

            // object_classification: declared class, and too heavy to push means fixed.
            if (m.declared == DeclaredClass::Fixed)
                o.objectClass = KPMP_OBJECT_FIXED;
            else if (o.pushForce >= km.robot.maxForce)
                o.objectClass = KPMP_OBJECT_TOO_HEAVY;
            else
                o.objectClass = m.declared == DeclaredClass::Constrained ? KPMP_OBJECT_CONSTRAINED : KPMP_OBJECT_FREE;

            // manipulatable_region: all around a free object, only at the ends
            // of its permitted axis for a constrained one.
            if (o.manipulatable())
            {
                std::vector<MRegion> all = m.shape.type == ShapeType::Circle
                                               ? sectorRegions(m.shape.radius, km.regionDepth)
                                               : faceRegions(m.shape.outline(), km.regionDepth);
                for (MRegion &reg : all)
                    if (o.objectClass == KPMP_OBJECT_FREE || alongAxis(reg.normal, o.axis))
                        o.regions.push_back(std::move(reg));
                linkOpposites(o.regions);
            }
            km.objects.push_back(std::move(o));
        }
        return km;
    }

}  // namespace kpmp
