#pragma once
// What `kpmp generate` lays out before it writes a scene: a layout of boxes, crates, places
// and walls in a room, drawn from a stream of its own per seed, and the robot that plans in it.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cli::generate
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
    inline bool clear(const std::vector<Box> &boxes, const Box &b, double gap)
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
        /// Above 0: the goal is crate 0's, at (goalX, goalY) within this tolerance (arm-clutter).
        double objectGoalTolerance = 0.0;
    };

    constexpr double kWall = 0.2, kGap = 0.05;

    /// The crates of the placing families: all alike, 0.4 m and 1 kg.
    constexpr double kCrateSize = 0.4, kCrateMass = 1.0, kPlaceTolerance = 0.3;

    /// A mobile base the generator can place: its scene entry and its
    /// semantic knowledge, both as the bundled scene it comes from has them.
    /// Every mobile layout keeps its boxes clear of a 0.8 m x 0.4 m footprint at
    /// the start, facing +x, so either base fits; the arm has a family of its own.
    struct RobotTemplate
    {
        const char *type;
        double goalTolerance;  ///< m: the bundled scene's
        nlohmann::json (*scene)(double x, double y);
        const char *turtle;  ///< the robot's individuals, in the generated scene's namespace
    };

    /// The robot named `type` (disc, car, arm), or null.
    const RobotTemplate *findRobot(const std::string &type);
    /// The disc: the robot when --robot is not given.
    const RobotTemplate &defaultRobot();

    // The families (generate_families.cpp): each fills `l`, or returns false when the bodies do not fit.
    bool corridor(Stream &rng, int n, Layout &l);
    bool goalRing(Stream &rng, int n, Layout &l);
    bool relocate(Stream &rng, int n, Layout &l);
    bool sort(Stream &rng, int k, int clutter, Layout &l);
    bool gap(Stream &rng, int n, Layout &l);
    bool armClutter(Stream &rng, int n, Layout &l);
    /// --shapes mixed: the layout's clutter (not its crates, not the gap's doorway box) turned
    /// into boxes, circles and regular pentagons or hexagons, a third each, drawn from a stream
    /// of their own, so the layout is the one `--shapes boxes` gives.
    void mixShapes(std::uint64_t seed, Layout &l, bool keepFirst);

    // The files (generate_files.cpp).
    nlohmann::json sceneJson(const std::string &name, const Layout &l, const RobotTemplate &robot);
    std::string ontologyTurtle(const std::string &name, const std::string &family, int n, std::uint64_t seed,
                               const std::string &base, const Layout &l, const RobotTemplate &robot,
                               const std::string &familyOptions);
}  // namespace cli::generate
