#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render.hpp"

namespace cli::render
{
    namespace
    {
        using nlohmann::json;

        // Colours: fixed objects red, as in the paper; movable ones by their class.
        const char *kFixed = "#d62728", *kFree = "#1f77b4", *kConstrained = "#e6b800", *kTooHeavy = "#7b3294";
        const char *kRobot = "#333333", *kGoal = "#2ca02c";

        const char *locationColour(const std::string &l)
        {
            return l == "contact" ? "#d62728" : l == "interaction" ? "#ff7f0e" : l == "plain" ? "#555555" : "#1f9e89";
        }

        /// World (m, y up) to picture (px, y down).
        struct Frame
        {
            double x0, y1, scale;
            double px(double x) const
            {
                return (x - x0) * scale;
            }
            double py(double y) const
            {
                return (y1 - y) * scale;
            }
        };

        std::string fmt(double v)
        {
            char t[32];
            std::snprintf(t, sizeof t, "%.2f", v);
            return t;
        }

        std::string escape(const std::string &s)
        {
            std::string out;
            for (char c : s)
                out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
            return out;
        }

        /// A shape ({"circle": r} or {"polygon": [[x, y]...]}) placed at pose [x, y, theta].
        std::string shapeAt(const Frame &f, const json &shape, const json &pose, const std::string &attrs)
        {
            const double x = pose[0], y = pose[1], t = pose.size() > 2 ? pose[2].get<double>() : 0.0;
            std::ostringstream o;
            if (shape.contains("circle"))
                o << "<circle cx=\"" << fmt(f.px(x)) << "\" cy=\"" << fmt(f.py(y)) << "\" r=\""
                  << fmt(shape["circle"].get<double>() * f.scale) << "\" " << attrs << "/>";
            else
            {
                o << "<polygon points=\"";
                for (const json &v : shape["polygon"])
                {
                    const double lx = v[0], ly = v[1];
                    o << fmt(f.px(x + std::cos(t) * lx - std::sin(t) * ly)) << ","
                      << fmt(f.py(y + std::sin(t) * lx + std::cos(t) * ly)) << " ";
                }
                o << "\" " << attrs << "/>";
            }
            return o.str();
        }

        std::string classColour(const json &knowledgeObject, const json &kappaObject)
        {
            const std::string c = knowledgeObject.value("classification", "free");
            if (c == "fixed")
                return "#999999";
            if (c == "too_heavy")
                return kTooHeavy;
            return kappaObject.value("class_now", c) == "constrained" ? kConstrained : kFree;
        }
    }  // namespace

    std::string sceneSvg(const Input &in)
    {
        const json &g = in.geometry;
        const double x0 = g["workspace"]["min"][0], y0 = g["workspace"]["min"][1];
        const double x1 = g["workspace"]["max"][0], y1 = g["workspace"]["max"][1];
        const double scale = 900.0 / std::max(x1 - x0, y1 - y0);
        const Frame f{x0, y1, scale};
        const double width = (x1 - x0) * scale, height = (y1 - y0) * scale;
        const bool hasPath = in.solution.is_object() && in.solution.contains("path");
        std::ostringstream o;
        o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width)
          << "\" height=\"" << fmt(height + 60) << "\" viewBox=\"0 0 " << fmt(width) << " " << fmt(height + 60)
          << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
          << "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
             "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#888\" "
             "stroke-width=\"1.5\"/></pattern></defs>\n"
          << "<rect id=\"workspace\" width=\"" << fmt(width) << "\" height=\"" << fmt(height)
          << "\" fill=\"#fafafa\" stroke=\"#000\"/>\n";

        if (in.solution.is_object() && in.solution.contains("tree"))
        {
            o << "<g id=\"tree\" stroke=\"#b8b8b8\" stroke-width=\"0.6\">\n";
            std::size_t n = 0;
            for (const json &e : in.solution["tree"])
            {
                if (++n > 40000)
                    break;  // enough to show the tree's shape; the file stays small enough to open
                o << "<line x1=\"" << fmt(f.px(e[0])) << "\" y1=\"" << fmt(f.py(e[1])) << "\" x2=\"" << fmt(f.px(e[2]))
                  << "\" y2=\"" << fmt(f.py(e[3])) << "\"/>\n";
            }
            o << "</g>\n";
        }

        for (const json &fx : g["fixed"])
            o << "<g id=\"fixed-" << escape(fx["name"]) << "\"><title>" << escape(fx["name"]) << " (fixed)</title>"
              << shapeAt(f, fx["shape"], fx["pose"], std::string("fill=\"") + kFixed + "\"") << "</g>\n";

        // mRegions at the start: active filled, switched off hatched.
        const json &objects = in.knowledge["objects"];
        const json &kappa = in.knowledge["kappa_at_start"]["objects"];
        for (std::size_t i = 0; i < objects.size(); ++i)
        {
            const json &pose = g["movable"][i]["pose"];
            for (std::size_t r = 0; r < objects[i]["regions"].size(); ++r)
            {
                const json &region = objects[i]["regions"][r];
                const bool active = kappa[i]["regions_active"][r].get<bool>();
                const std::string id = "region-" + objects[i]["name"].get<std::string>() + "-" + std::to_string(r);
                o << "<g id=\"" << escape(id) << "\" class=\"" << (active ? "active" : "inactive") << "\"><title>"
                  << escape(objects[i]["name"]) << " mRegion " << r << (active ? " (active)" : " (switched off)")
                  << "</title>"
                  << shapeAt(f, json{{"polygon", region["polygon"]}}, pose,
                             active ? "fill=\"#2ca02c\" fill-opacity=\"0.18\" stroke=\"#2ca02c\" stroke-width=\"0.8\""
                                    : "fill=\"url(#hatch)\" stroke=\"#888\" stroke-width=\"0.8\"")
                  << "</g>\n";
            }
        }

        for (std::size_t i = 0; i < g["movable"].size(); ++i)
        {
            const json &m = g["movable"][i];
            const std::string name = m["name"];
            const std::string colour = classColour(objects[i], kappa[i]);
            o << "<g id=\"object-" << escape(name) << "\"><title>" << escape(name) << " ("
              << escape(kappa[i].value("class_now", "free")) << ")</title>"
              << shapeAt(f, m["shape"], m["pose"], "fill=\"" + colour + "\" fill-opacity=\"0.85\" stroke=\"#000\"");
            if (hasPath)
            {
                const json &path = in.solution["path"];
                o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" stroke-dasharray=\"4 3\" points=\"";
                for (const json &s : path)
                    o << fmt(f.px(s["objects"][name][0])) << "," << fmt(f.py(s["objects"][name][1])) << " ";
                o << "\"/>" << shapeAt(f, m["shape"], path.back()["objects"][name],
                                       "fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\" stroke-dasharray=\"5 3\"");
            }
            o << "</g>\n";
        }

        // Goal (at the start pose of the object it may be attached to), start and path.
        const json &goal = g["goal"];
        // Places objects must get to: dashed circles, each named after its object.
        if (goal.contains("place"))
            for (const json &p : goal["place"])
                o << "<g class=\"place\"><title>place of " << p["object"].get<std::string>() << "</title><circle cx=\""
                  << fmt(f.px(p["position"][0])) << "\" cy=\"" << fmt(f.py(p["position"][1])) << "\" r=\""
                  << fmt(std::max(3.0, p["tolerance"].get<double>() * scale)) << "\" fill=\"" << kGoal
                  << "\" fill-opacity=\"0.15\" stroke=\"" << kGoal << "\" stroke-width=\"2\" stroke-dasharray=\"6 3\"/></g>\n";
        const bool toolGoal = goal.contains("position");
        double gx = toolGoal ? goal["position"][0].get<double>() : 0.0, gy = toolGoal ? goal["position"][1].get<double>() : 0.0;
        if (toolGoal && goal.contains("object"))
            for (const json &m : g["movable"])
                if (m["name"] == goal["object"])
                {
                    const double t = m["pose"][2], lx = gx, ly = gy;
                    gx = m["pose"][0].get<double>() + std::cos(t) * lx - std::sin(t) * ly;
                    gy = m["pose"][1].get<double>() + std::sin(t) * lx + std::cos(t) * ly;
                }
        if (toolGoal)
            o << "<g id=\"goal\"><title>goal</title><circle cx=\"" << fmt(f.px(gx)) << "\" cy=\"" << fmt(f.py(gy))
              << "\" r=\"" << fmt(std::max(3.0, goal["tolerance"].get<double>() * scale)) << "\" fill=\"" << kGoal
              << "\" fill-opacity=\"0.25\" stroke=\"" << kGoal << "\" stroke-width=\"2\"/></g>\n";
        o << "<g id=\"robot-start\"><title>start</title>";
        for (const json &b : g["robot"]["bodies"])
            o << shapeAt(f, b["shape"], b["pose"], std::string("fill=\"#cccccc\" stroke=\"") + kRobot + "\"");
        o << "</g>\n";
        if (hasPath)
        {
            const json &path = in.solution["path"];
            o << "<g id=\"robot-path\" stroke-width=\"2.5\" fill=\"none\">\n";
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
                o << "<line x1=\"" << fmt(f.px(path[i]["robot"][0])) << "\" y1=\"" << fmt(f.py(path[i]["robot"][1]))
                  << "\" x2=\"" << fmt(f.px(path[i + 1]["robot"][0])) << "\" y2=\"" << fmt(f.py(path[i + 1]["robot"][1]))
                  << "\" stroke=\"" << locationColour(path[i].value("location", "move")) << "\"/>\n";
            o << "</g>\n<g id=\"robot-end\"><title>end</title>";
            const json &end = path.back()["robot_bodies"];
            for (std::size_t b = 0; b < g["robot"]["bodies"].size(); ++b)
                o << shapeAt(f, g["robot"]["bodies"][b]["shape"], end[b],
                             std::string("fill=\"#888888\" fill-opacity=\"0.6\" stroke=\"") + kRobot + "\"");
            o << "</g>\n";
        }

        // Legend and caption.
        const double ly = height + 24;
        const std::pair<const char *, const char *> legend[] = {{kFixed, "fixed"}, {kFree, "free-mObject"},
                                                                {kConstrained, "constrained"}, {kTooHeavy, "too heavy"},
                                                                {"#1f9e89", "path: move"}, {"#ff7f0e", "near"},
                                                                {"#d62728", "contact"}};
        double lx = 8;
        for (const auto &[colour, text] : legend)
        {
            o << "<rect x=\"" << fmt(lx) << "\" y=\"" << fmt(ly - 11) << "\" width=\"12\" height=\"12\" fill=\"" << colour
              << "\"/><text x=\"" << fmt(lx + 16) << "\" y=\"" << fmt(ly) << "\">" << text << "</text>\n";
            lx += 30 + 7.5 * std::string(text).size();
        }
        if (in.solution.is_object())
            o << "<text id=\"caption\" x=\"8\" y=\"" << fmt(ly + 22) << "\">"
              << escape(g["name"].get<std::string>() + ": " + in.solution.value("mode", "") + "-" +
                        in.solution.value("planner", "") + ", seed " + std::to_string(in.solution.value("seed", 0)) +
                        (in.solution.value("exact", false) ? ", solved" : ", not solved") + ", power " +
                        fmt(in.solution.value("power", 0.0)) + " W")
              << "</text>\n";
        o << "</svg>\n";
        return o.str();
    }
}  // namespace cli::render
