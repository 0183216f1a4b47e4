// kpmp generate: clutter scenes with N movable objects, deterministic by seed,
// written as a scene file and its ontology. The families (generate/generate_families.cpp):
//   corridor     a walled corridor strewn with boxes between the robot and the goal;
//   goal-ring    a goal in the middle of a room, surrounded by rings of boxes;
//   relocate     a room, growing with N, where one crate must be pushed onto a place
//                among N boxes (goal.place);
//   sort         K crates to K places in a row along the east wall, among clutter;
//   gap          a wall across the room with a doorway that a box, turned at random,
//                nearly fills (2 to 6 cm to spare), between the robot and the goal,
//                among N boxes of clutter;
//   arm-clutter  the bundled arm pushing a crate to a goal within its reach, among N small
//                boxes strewn where it sweeps.
// --shapes mixed turns the clutter into boxes, circles and regular polygons in the same layout.
// The robot is one of the bundled robots, with its bundled parameters (their sources are
// in the bundled scene's ontology): the holonomic disc of scenes/holonomic-push.ttl or the
// car of scenes/car-push.ttl, and for arm-clutter the arm of scenes/arm-push.ttl. The boxes
// are light cubes of the bundled scenes' floor friction (0.5), 0.5 to 1.5 kg, 0.3 to 0.5 m
// (arm-clutter's 0.2 to 0.5 kg, 0.1 to 0.18 m).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "generate/generate_layout.hpp"

namespace cli
{
    namespace
    {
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
        using namespace generate;
        if (args.empty() || (args[0] != "corridor" && args[0] != "goal-ring" && args[0] != "relocate" &&
                             args[0] != "sort" && args[0] != "gap" && args[0] != "arm-clutter"))
            return usageError("generate needs a family: corridor, goal-ring, relocate, sort, gap or arm-clutter");
        const std::string family = args[0];
        const bool arm = family == "arm-clutter";
        long long n = family == "sort" ? 3 : 10, seed = 1, clutter = 10;
        std::string out, name, base;
        const RobotTemplate *robot = arm ? findRobot("arm") : &defaultRobot();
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
                if (arm)
                    return usageError("generate arm-clutter: its robot is the arm (no --robot " + type + ")");
                robot = type == "arm" ? nullptr : findRobot(type);
                if (!robot)
                    return usageError("generate --robot: " + type +
                                      (type == "arm" ? " plans in the arm-clutter family only" : " is not disc or car"));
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
                        : arm                   ? armClutter(rng, count, layout)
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
