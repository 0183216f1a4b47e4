// kpmp render: a picture of a scene, and of a plan (made now with --plan, or
// read from a `kpmp plan --trace` result with --result), as SVG, and as an
// animated HTML page with --animate.
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "plan_options.hpp"
#include "png_export.hpp"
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

        /// Writes `text` to `path`, creating its directory; "" or what went wrong.
        std::string writeFile(const std::string &path, const std::string &text)
        {
            const std::filesystem::path dir = std::filesystem::path(path).parent_path();
            std::error_code ec;
            if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
            {
                std::filesystem::create_directories(dir, ec);
                if (ec)
                    return "cannot create the directory " + dir.string() + ": " + ec.message();
            }
            std::ofstream out(path);
            if (!out)
                return "cannot open " + path + " for writing: " + std::strerror(errno);
            out << text;
            out.close();
            return out ? "" : "cannot write " + path + ": " + std::strerror(errno);
        }
    }  // namespace

    int renderCommand(const std::vector<std::string> &args)
    {
        std::string scenePath, resultPath, out, animate, error;
        bool plan = false, tree = false;
        PlanOptions options;  // every option of `kpmp plan`, for --plan
        bool planOptionGiven = false;
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &a = args[i];
            const bool hasValue = i + 1 < args.size();
            const OptionRead read = readPlanOption(args, i, options, error);
            if (read == OptionRead::Bad)
                return usageError(error);
            if (read == OptionRead::Taken)
            {
                planOptionGiven = true;
                continue;
            }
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
            else if (!a.empty() && a[0] == '-')
                return usageError("render: bad or incomplete option " + a);
            else if (scenePath.empty())
                scenePath = a;
            else
                return usageError("render: more than one scene given");
        }
        if (planOptionGiven && !plan)
            return usageError("render: planner options need --plan");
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
        bool solved = true;  // a scene alone, or a result file's verdict below
        if (plan)
        {
            kpmp_planner *p = nullptr;
            kpmp_solution *s = nullptr;
            st = createPlanner(scene, options, &p);
            if (st == KPMP_OK)
                st = kpmp_planner_solve(p, &s);
            if (st == KPMP_OK)
            {
                kpmp_metrics m;
                m.struct_size = sizeof m;
                st = kpmp_solution_metrics(s, &m);
                solved = m.solved != 0;
            }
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
            solved = in.solution.value("solved", false);
        }
        std::string png;  // beside an .svg, for documents that take raster images only
        if (!out.empty())
        {
            const std::string svg = render::sceneSvg(in);
            if (!(error = writeFile(out, svg)).empty())
                return usageError("--out: " + error);
            if (out.size() > 4 && out.compare(out.size() - 4, 4, ".svg") == 0)
            {
                png = out.substr(0, out.size() - 4) + ".png";
                if (!writePng(svg, png, error))
                {
                    std::fprintf(stderr, "kpmp render: no %s: %s\n", png.c_str(), error.c_str());
                    png.clear();
                }
            }
        }
        if (!animate.empty() && !(error = writeFile(animate, render::animationHtml(in))).empty())
            return usageError("--animate: " + error);
        std::printf("wrote %s%s%s%s%s\n", out.c_str(), png.empty() ? "" : (", " + png).c_str(),
                    out.empty() || animate.empty() ? "" : " and ", animate.c_str(),
                    solved ? "" : " (the plan does not reach the goal)");
        // As `kpmp plan`: a picture of a plan that does not reach the goal exits 1.
        return solved ? kExitSolved : kExitUnsolved;
    }
}  // namespace cli
