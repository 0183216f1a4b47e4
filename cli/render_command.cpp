// kpmp render: a picture of a scene, and of a plan (made now with --plan, or
// read from a `kpmp plan --trace` result with --result), as SVG, and as an
// animated HTML page with --animate.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "render/render.hpp"

namespace cli
{
    namespace
    {
        /// Calls a `char **out` function of the C ABI and parses what it returns.
        template <typename Call>
        kpmp_status takeJson(Call &&call, nlohmann::json &out)
        {
            char *text = nullptr;
            const kpmp_status st = call(&text);
            if (st == KPMP_OK)
                out = nlohmann::json::parse(text);
            kpmp_string_free(text);
            return st;
        }

        bool writeFile(const std::string &path, const std::string &text)
        {
            std::ofstream out(path);
            out << text;
            return static_cast<bool>(out);
        }
    }  // namespace

    int renderCommand(const std::vector<std::string> &args)
    {
        std::string scenePath, resultPath, out, animate;
        bool plan = false, tree = false;
        kpmp_planner_def def;
        kpmp_planner_def_default(&def);
        std::string planner;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const bool hasValue = i + 1 < args.size();
            long long n = 0;
            double d = 0.0;
            if (a == "--plan")
                plan = true;
            else if (a == "--tree")
                tree = true;
            else if (a == "--result" && hasValue)
                resultPath = args[++i];
            else if (a == "--out" && hasValue)
                out = args[++i];
            else if (a == "--animate" && hasValue)
                animate = args[++i];
            else if (a == "--planner" && hasValue)
                planner = args[++i];
            else if (a == "--mode" && hasValue)
            {
                if (kpmp_mode_from_name(args[++i].c_str(), &def.mode) != KPMP_OK)
                    return usageError(std::string("--mode: ") + kpmp_last_error());
            }
            else if (a == "--seed" && hasValue && parseWhole(args[i + 1].c_str(), 1, 4294967295LL, n))
                def.seed = static_cast<uint32_t>(n), ++i;
            else if (a == "--time-limit" && hasValue && parseNumber(args[i + 1].c_str(), d) && d > 0.0)
                def.time_limit_s = d, ++i;
            else if (!a.empty() && a[0] == '-')
                return usageError("render: bad or incomplete option " + a);
            else if (scenePath.empty())
                scenePath = a;
            else
                return usageError("render: more than one scene given");
        }
        if (scenePath.empty() || (out.empty() && animate.empty()))
            return usageError("render needs a SCENE and --out FILE.svg, --animate FILE.html or both");
        if (plan && !resultPath.empty())
            return usageError("render: --plan and --result exclude each other");
        if (!animate.empty() && !plan && resultPath.empty())
            return usageError("render: --animate needs a plan (--plan or --result)");
        if (tree && !plan)
            return usageError("render: --tree needs --plan (a result file holds no tree)");

        kpmp_scene *scene = nullptr;
        kpmp_status st = kpmp_scene_load_file(&scene, scenePath.c_str());
        if (st != KPMP_OK)
            return libraryError(st);
        render::Input in;
        st = takeJson([&](char **t) { return kpmp_scene_geometry_json(scene, t); }, in.geometry);
        if (st == KPMP_OK)
            st = takeJson([&](char **t) { return kpmp_scene_knowledge_json(scene, t); }, in.knowledge);
        if (st != KPMP_OK)
        {
            kpmp_scene_destroy(scene);
            return libraryError(st);
        }
        if (plan)
        {
            if (!planner.empty())
                def.planner = planner.c_str();
            kpmp_planner *p = nullptr;
            kpmp_solution *s = nullptr;
            st = kpmp_planner_create(&p, scene, &def);
            if (st == KPMP_OK)
                st = kpmp_planner_solve(p, &s);
            if (st == KPMP_OK)
                st = takeJson([&](char **t) { return kpmp_solution_json(s, KPMP_JSON_PATH | (tree ? KPMP_JSON_TREE : 0), t); },
                              in.solution);
            kpmp_solution_destroy(s);
            kpmp_planner_destroy(p);
            if (st != KPMP_OK)
            {
                kpmp_scene_destroy(scene);
                return libraryError(st);
            }
        }
        kpmp_scene_destroy(scene);
        if (!resultPath.empty())
        {
            std::ifstream file(resultPath);
            if (!file)
                return usageError("--result: cannot open " + resultPath);
            in.solution = nlohmann::json::parse(file, nullptr, false);
            if (in.solution.is_discarded() || !in.solution.contains("path"))
                return usageError("--result: " + resultPath + " is not the JSON of `kpmp plan --trace`");
            if (in.solution.value("scene", "") != in.geometry.value("name", ""))
                return usageError("--result: it is a plan of scene \"" + in.solution.value("scene", "") + "\"");
        }
        if (!out.empty() && !writeFile(out, render::sceneSvg(in)))
            return usageError("--out: cannot write " + out);
        if (!animate.empty() && !writeFile(animate, render::animationHtml(in)))
            return usageError("--animate: cannot write " + animate);
        std::printf("wrote %s%s%s\n", out.c_str(), out.empty() || animate.empty() ? "" : " and ", animate.c_str());
        return 0;
    }
}  // namespace cli
