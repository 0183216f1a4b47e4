// kpmp generate: clutter scenes with N movable boxes, deterministic by seed,
// written as a scene file and its ontology. Four families:
//   corridor   a walled corridor strewn with boxes between the robot and the goal;
//   goal-ring  a goal in the middle of a room, surrounded by rings of boxes;
//   relocate   a room, growing with N, where one crate must be pushed onto a place
//              among N boxes (goal.place);
//   sort       K crates to K places in a row along the east wall, among clutter;
//   gap        a wall across the room with a doorway that a box, turned at random,
//              nearly fills (2 to 6 cm to spare), between the robot and the goal,
//              among N boxes of clutter.
// --shapes mixed turns the clutter into boxes, circles and regular polygons in the same layout.
// The robot is one of the bundled mobile bases, with its bundled parameters
// (their sources are in the bundled scene's ontology): the holonomic disc of
// scenes/holonomic-push.ttl or the car of scenes/car-push.ttl. The boxes are
// light cubes of the bundled scenes' floor friction (0.5), 0.5 to 1.5 kg, 0.3 to 0.5 m.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"

namespace cli
{
    namespace
    {
        /// splitmix64: the same stream on every platform and compiler (the
        /// standard library's distributions are not).
        class Stream
        {
        public:
            explicit Stream(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 1)
            {
            }
            /// A stream no other seed's overlaps. The constructor's streams are one sequence
            /// entered at different points (seed s + k's is seed s's, k draws on): kept for the
            /// corridor and goal-ring families, whose bundled scenes come from them; the placing
            /// families scramble the seed first.
            static Stream independent(std::uint64_t seed)
            {
                Stream s(0);
                s.state_ = seed;
                const double scrambled = s.uniform(0.0, 1.0);
                s.state_ = static_cast<std::uint64_t>(scrambled * 9007199254740992.0) * 0x9E3779B97F4A7C15ull + 1;
                return s;
            }
            double uniform(double lo, double hi)
            {
                std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
                z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
                z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
                z ^= z >> 31;
                return lo + (hi - lo) * static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
            }

        private:
            std::uint64_t state_;
        };

        /// What a clutter body is (--shapes mixed); every kind fits in its box's corner circle.
        enum class Kind
        {
            Box,
            Circle,   ///< radius size / 2
            Polygon,  ///< regular, `sides` corners on a circle of radius size / 2
        };

        struct Box
        {
            double x, y, theta, size, mass;
            Kind kind = Kind::Box;
            int sides = 4;
        };

        /// Two boxes (as circles around their corners) keep `gap` apart.
        bool clear(const std::vector<Box> &boxes, const Box &b, double gap)
        {
            for (const Box &o : boxes)
                if (std::hypot(o.x - b.x, o.y - b.y) < (o.size + b.size) * M_SQRT1_2 + gap)
                    return false;
            return true;
        }

        struct Layout
        {
            double width, height;
            double startX, startY, goalX, goalY;
            std::vector<Box> boxes;
            /// Objects to place (relocate, sort): crate k goes to places[k]; the goal is theirs.
            std::vector<Box> crates;
            std::vector<std::array<double, 2>> places;
            /// Fixed bodies besides the outer walls (gap): width, depth, x, y.
            std::vector<std::array<double, 4>> walls;
        };

        constexpr double kWall = 0.2, kGap = 0.05;

        /// A mobile base the generator can place: its scene entry and its
        /// semantic knowledge, both as the bundled scene it comes from has them.
        /// Every layout keeps its boxes clear of a 0.8 m x 0.4 m footprint at the
        /// start, facing +x, so either fits.
        struct RobotTemplate
        {
            const char *type;
            double goalTolerance;  ///< m: the bundled scene's
            nlohmann::json (*scene)(double x, double y);
            const char *turtle;  ///< the robot's individuals, in the generated scene's namespace
        };

        const RobotTemplate kRobots[] = {
            {"disc", 0.3,
             [](double x, double y) {
                 return nlohmann::json{{"type", "disc"}, {"name", "robot"}, {"start", {x, y}}};
             },
             "# The holonomic disc of scenes/holonomic-push.ttl (the sources of its values are given there).\n"
             ":robot a owl:NamedIndividual, kp:Robot ;\n"
             "    kp:hasRadius \"0.2\"^^xsd:double ;\n"
             "    kp:hasMass \"2.0\"^^xsd:double ;\n"
             "    kp:hasFriction \"0.05\"^^xsd:double ;\n"
             "    kp:hasDynamicProperties :robot_dynamics .\n\n"
             ":robot_dynamics a owl:NamedIndividual, kp:DynamicProperties ;\n"
             "    kp:hasForceRangeMin \"0.0\"^^xsd:double ;\n"
             "    kp:hasForceRangeMax \"12.0\"^^xsd:double ;\n"
             "    kp:hasMaxForce \"40.0\"^^xsd:double ;\n"
             "    kp:hasMaxSpeed \"4.0\"^^xsd:double ;\n"
             "    kp:hasLinearDamping \"6.0\"^^xsd:double .\n\n"},
            {"car", 0.5,
             [](double x, double y) {
                 return nlohmann::json{{"type", "car"},
                                       {"name", "car"},
                                       {"start", {x, y, 0.0}},
                                       {"chassis", {{"length", 0.8}, {"width", 0.4}}},
                                       {"wheel_radius", 0.05},
                                       {"max_steer_angle", 0.5},
                                       {"max_steer_torque", 0.3},
                                       {"steer_friction", 0.05},
                                       {"max_lateral_impulse", 0.3},
                                       {"rolling_resistance", 2.0}};
             },
             "# The car of scenes/car-push.ttl and car-push.json (the sources of its values are given there).\n"
             ":car a owl:NamedIndividual, kp:Robot ;\n"
             "    kp:hasMass \"4.0\"^^xsd:double ;\n"
             "    kp:hasDynamicProperties :car_dynamics .\n\n"
             ":car_dynamics a owl:NamedIndividual, kp:DynamicProperties ;\n"
             "    kp:hasForceRangeMin \"0.0\"^^xsd:double ;\n"
             "    kp:hasForceRangeMax \"12.0\"^^xsd:double ;\n"
             "    kp:hasMaxForce \"40.0\"^^xsd:double ;\n"
             "    kp:hasMaxSpeed \"3.0\"^^xsd:double .\n\n"},
        };

        Box randomBox(Stream &rng, double x, double y)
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

        /// The crates of the placing families: all alike, 0.4 m and 1 kg.
        constexpr double kCrateSize = 0.4, kCrateMass = 1.0, kPlaceTolerance = 0.3;

        /// Far enough from every place that a box there leaves the place free.
        bool clearOfPlaces(const Layout &l, const Box &b)
        {
            for (const auto &p : l.places)
                if (std::hypot(p[0] - b.x, p[1] - b.y) < kPlaceTolerance + b.size * M_SQRT1_2 + 0.1)
                    return false;
            return true;
        }

        /// A box clear of the robot's start footprint, the crates and the other boxes, in the room.
        bool scatterBoxes(Stream &rng, int n, Layout &l)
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
        double roomSide(int bodies)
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

        const char *kindName(const Box &b)
        {
            return b.kind == Kind::Box ? "box" : b.kind == Kind::Circle ? "circle" : b.sides == 5 ? "pentagon" : "hexagon";
        }

        nlohmann::json shapeJson(const Box &b)
        {
            if (b.kind == Kind::Box)
                return {{"type", "box"}};
            if (b.kind == Kind::Circle)
                return {{"type", "circle"}};
            nlohmann::json vertices = nlohmann::json::array();
            for (int k = 0; k < b.sides; ++k)
            {
                const double a = 2.0 * M_PI * k / b.sides;
                vertices.push_back({std::round(0.5 * b.size * std::cos(a) * 1e4) / 1e4,
                                    std::round(0.5 * b.size * std::sin(a) * 1e4) / 1e4});
            }
            return {{"type", "polygon"}, {"vertices", vertices}};
        }

        nlohmann::json sceneJson(const std::string &name, const Layout &l, const RobotTemplate &robot)
        {
            using nlohmann::json;
            const auto wall = [](const char *n, double w, double d, double x, double y) {
                return json{{"name", n}, {"shape", {{"type", "box"}, {"width", w}, {"depth", d}}}, {"pose", {x, y}}};
            };
            json fixed = json::array();
            // A long corridor's south and north walls in pieces of at most 50 m (a scene's limit on a
            // box's side); one piece, and its plain name, up to that.
            const int pieces = static_cast<int>(std::ceil(l.width / 50.0));
            for (const auto &[side, y] : {std::pair{"wall_south", 0.5 * kWall}, {"wall_north", l.height - 0.5 * kWall}})
                for (int k = 0; k < pieces; ++k)
                {
                    const std::string n = pieces == 1 ? side : std::string(side) + "_" + std::to_string(k);
                    fixed.push_back(wall(n.c_str(), l.width / pieces, kWall, (k + 0.5) * l.width / pieces, y));
                }
            fixed.push_back(wall("wall_west", kWall, l.height - 2 * kWall, 0.5 * kWall, 0.5 * l.height));
            fixed.push_back(wall("wall_east", kWall, l.height - 2 * kWall, l.width - 0.5 * kWall, 0.5 * l.height));
            for (std::size_t i = 0; i < l.walls.size(); ++i)
                fixed.push_back(wall(i == 0 ? "wall_door_south" : "wall_door_north", l.walls[i][0], l.walls[i][1],
                                     l.walls[i][2], l.walls[i][3]));
            json movable = json::array(), place = json::array();
            for (std::size_t i = 0; i < l.crates.size(); ++i)
            {
                const std::string crate = "crate_" + std::to_string(i);
                movable.push_back({{"name", crate},
                                   {"shape", {{"type", "box"}}},
                                   {"pose", {l.crates[i].x, l.crates[i].y, l.crates[i].theta}}});
                place.push_back({{"object", crate},
                                 {"position", {l.places[i][0], l.places[i][1]}},
                                 {"tolerance", kPlaceTolerance}});
            }
            const json goal = l.crates.empty()
                                  ? json{{"position", {l.goalX, l.goalY}}, {"tolerance", robot.goalTolerance}}
                                  : json{{"place", place}};
            for (std::size_t i = 0; i < l.boxes.size(); ++i)
                movable.push_back({{"name", std::string(kindName(l.boxes[i])) + "_" + std::to_string(i)},
                                   {"shape", shapeJson(l.boxes[i])},
                                   {"pose", {l.boxes[i].x, l.boxes[i].y, l.boxes[i].theta}}});
            return {{"format", "kpmp-scene"},
                    {"version", 1},
                    {"name", name},
                    {"ontology", name + ".ttl"},
                    {"workspace", {{"min", {0, 0}}, {"max", {l.width, l.height}}}},
                    {"robot", robot.scene(l.startX, l.startY)},
                    {"fixed", fixed},
                    {"movable", movable},
                    {"goal", goal},
                    {"planner", {{"name", "kpiece"}, {"mode", "kappa"}, {"seed", 1}, {"time_limit", 60}}}};
        }

        std::string ontologyTurtle(const std::string &name, const std::string &family, int n, std::uint64_t seed,
                                   const std::string &base, const Layout &l, const RobotTemplate &robot,
                                   const std::string &familyOptions)
        {
            std::string t;
            char line[512];
            const std::string robotOption =
                familyOptions + (&robot == &kRobots[0] ? "" : std::string(" --robot ") + robot.type);
            std::snprintf(line, sizeof line,
                          "# Generated by `kpmp generate %s --objects %d --seed %llu%s`: semantic knowledge of %s.json.\n",
                          family.c_str(), n, static_cast<unsigned long long>(seed), robotOption.c_str(), name.c_str());
            t += line;
            t += "@prefix :     <urn:kpmp:scene:" + name + "#> .\n"
                 "@prefix kp:   <urn:kpmp:ontology#> .\n"
                 "@prefix owl:  <http://www.w3.org/2002/07/owl#> .\n"
                 "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                 "@prefix xsd:  <http://www.w3.org/2001/XMLSchema#> .\n\n"
                 "<urn:kpmp:scene:" + name + "> a owl:Ontology ;\n    owl:imports <" + base + "> .\n\n";
            t += robot.turtle;
            if (!l.crates.empty())
                t += "# The crates to place: free-mObjects, alike.\n";
            for (std::size_t i = 0; i < l.crates.size(); ++i)
            {
                std::snprintf(line, sizeof line,
                              ":crate_%zu a owl:NamedIndividual, kp:FreeManipulatableObject ;\n"
                              "    kp:hasWidth \"%.4f\"^^xsd:double ;\n    kp:hasDepth \"%.4f\"^^xsd:double ;\n"
                              "    kp:hasHeight \"%.4f\"^^xsd:double ;\n    kp:hasMass \"%.4f\"^^xsd:double ;\n"
                              "    kp:hasFriction \"0.5\"^^xsd:double ;\n    kp:hasGravity true .\n",
                              i, kCrateSize, kCrateSize, kCrateSize, kCrateMass);
                t += line;
            }
            bool mixed = false;
            for (const Box &b : l.boxes)
                mixed = mixed || b.kind != Kind::Box;
            t += mixed ? "# Light boxes, circles and regular polygons, free-mObjects, with the bundled cubes' floor friction.\n"
                       : "# Light boxes, free-mObjects, with the bundled cubes' floor friction.\n";
            for (std::size_t i = 0; i < l.boxes.size(); ++i)
            {
                const Box &b = l.boxes[i];
                // A box's size is the ontology's; a circle's radius too; a polygon's corners are the scene's.
                std::string size;
                if (b.kind == Kind::Box)
                {
                    std::snprintf(line, sizeof line, "    kp:hasWidth \"%.4f\"^^xsd:double ;\n    kp:hasDepth \"%.4f\"^^xsd:double ;\n",
                                  b.size, b.size);
                    size = line;
                }
                else if (b.kind == Kind::Circle)
                {
                    std::snprintf(line, sizeof line, "    kp:hasRadius \"%.4f\"^^xsd:double ;\n", 0.5 * b.size);
                    size = line;
                }
                std::snprintf(line, sizeof line,
                              ":%s_%zu a owl:NamedIndividual, kp:FreeManipulatableObject ;\n%s"
                              "    kp:hasHeight \"%.4f\"^^xsd:double ;\n    kp:hasMass \"%.4f\"^^xsd:double ;\n"
                              "    kp:hasFriction \"0.5\"^^xsd:double ;\n    kp:hasGravity true .\n",
                              kindName(b), i, size.c_str(), b.size, b.mass);
                t += line;
            }
            return t;
        }

        /// The base vocabulary when --base-ontology is not given: the repository's
        /// copy from the working directory, else the installed one.
        constexpr const char *kLocalBase = "scenes/ontology/kpmp.ttl";

        std::string defaultBaseOntology()
        {
            if (std::filesystem::is_regular_file(kLocalBase))
                return kLocalBase;
            if (std::filesystem::is_regular_file(KPMP_INSTALLED_BASE_ONTOLOGY))
                return KPMP_INSTALLED_BASE_ONTOLOGY;
            return {};
        }
    }  // namespace

    int generateCommand(const std::vector<std::string> &args)
    {
        if (args.empty() ||
            (args[0] != "corridor" && args[0] != "goal-ring" && args[0] != "relocate" && args[0] != "sort" &&
             args[0] != "gap"))
            return usageError("generate needs a family: corridor, goal-ring, relocate, sort or gap");
        const std::string family = args[0];
        long long n = family == "sort" ? 3 : 10, seed = 1, clutter = 10;
        std::string out, name, base;
        const RobotTemplate *robot = &kRobots[0];
        bool mixed = false;
        for (std::size_t i = 1; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const bool hasValue = i + 1 < args.size();
            if (a == "--objects" && hasValue && parseWhole(args[i + 1].c_str(), 0, 1024, n))
                ++i;
            else if (a == "--clutter" && hasValue && family == "sort" && parseWhole(args[i + 1].c_str(), 0, 1024, clutter))
                ++i;
            else if (a == "--seed" && hasValue && parseWhole(args[i + 1].c_str(), 0, 4294967295LL, seed))
                ++i;
            else if (a == "--out" && hasValue)
                out = args[++i];
            else if (a == "--name" && hasValue)
                name = args[++i];
            else if (a == "--base-ontology" && hasValue)
                base = args[++i];
            else if (a == "--shapes" && hasValue && (args[i + 1] == "boxes" || args[i + 1] == "mixed"))
                mixed = args[++i] == "mixed";
            else if (a == "--shapes")
                return usageError("generate --shapes needs boxes or mixed" + (hasValue ? ", not " + args[i + 1] : ""));
            else if (a == "--robot" && hasValue)
            {
                const std::string type = args[++i];
                robot = nullptr;
                for (const RobotTemplate &t : kRobots)
                    if (type == t.type)
                        robot = &t;
                if (!robot)
                    return usageError("generate --robot: " + type + " is not disc or car");
            }
            else if (a == "--objects" || a == "--clutter")
                return usageError("generate " + a + " needs a whole number from 0 to 1024" +
                                  (a == "--clutter" && family != "sort" ? " (and only sort takes it)" : "") +
                                  (hasValue ? ", not " + args[i + 1] : ""));
            else if (a == "--seed")
                return usageError("generate --seed needs a whole number from 0 to 4294967295" +
                                  (hasValue ? ", not " + args[i + 1] : ""));
            else
                return usageError("generate: bad or incomplete option " + a);
        }
        if (out.empty())
            return usageError("generate needs --out DIR");
        if (name.empty())
            name = family + "-" + std::to_string(n);
        Stream rng = family == "corridor" || family == "goal-ring" ? Stream(static_cast<std::uint64_t>(seed))
                                                                   : Stream::independent(static_cast<std::uint64_t>(seed));
        Layout layout;
        const int count = static_cast<int>(n);
        const bool ok = family == "corridor"    ? corridor(rng, count, layout)
                        : family == "goal-ring" ? goalRing(rng, count, layout)
                        : family == "relocate"  ? relocate(rng, count, layout)
                        : family == "gap"       ? gap(rng, count, layout)
                                                : sort(rng, count, static_cast<int>(clutter), layout);
        if (!ok)
            return usageError("generate: " + std::to_string(n) + " objects do not fit a " + family + " scene");
        if (mixed)
            mixShapes(static_cast<std::uint64_t>(seed), layout, family == "gap");
        std::error_code ec;
        std::filesystem::create_directories(out, ec);
        if (ec)
            return usageError("--out: cannot create " + out + ": " + ec.message());
        // The scene's ontology imports the base vocabulary by a path relative to itself.
        if (base.empty() && (base = defaultBaseOntology()).empty())
            return usageError(std::string("--base-ontology: neither ") + kLocalBase + " nor " +
                              KPMP_INSTALLED_BASE_ONTOLOGY +
                              " is a file (give the path of the base ontology, scenes/ontology/kpmp.ttl)");
        if (!std::filesystem::is_regular_file(base))
            return usageError("--base-ontology: " + base +
                              " is not a file (give the path of the base ontology, scenes/ontology/kpmp.ttl)");
        const std::string import = std::filesystem::relative(std::filesystem::absolute(base),
                                                             std::filesystem::absolute(out), ec)
                                       .generic_string();
        if (ec || import.empty())
            return usageError("--base-ontology: cannot reach " + base + " from " + out);
        const std::string scenePath = out + "/" + name + ".json", ontologyPath = out + "/" + name + ".ttl";
        std::ofstream(scenePath) << sceneJson(name, layout, *robot).dump(2) << "\n";
        std::ofstream(ontologyPath) << ontologyTurtle(name, family, static_cast<int>(n),
                                                      static_cast<std::uint64_t>(seed), import, layout, *robot,
                                                      (family == "sort" ? " --clutter " + std::to_string(clutter) : "") +
                                                          (mixed ? " --shapes mixed" : ""));
        // The generated pair must load: check it the way every user of the scene will.
        kpmp_scene *scene = nullptr;
        const kpmp_status st = kpmp_scene_load_file(&scene, scenePath.c_str());
        kpmp_scene_destroy(scene);
        if (st != KPMP_OK)
            return libraryError(st);
        std::printf("%s\n%s\n", scenePath.c_str(), ontologyPath.c_str());
        return 0;
    }
}  // namespace cli
