// The scene picture: walls, mRegions, objects in their own colours with their names, places,
// the goal, the robot at the start and the end, the path coloured by location class, a
// legend of exactly the kinds of marks drawn, and a scale bar.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "render.hpp"
#include "style.hpp"

namespace cli::render
{
    namespace
    {
        using nlohmann::json;

        std::string fmt(double v)
        {
            char t[32];
            std::snprintf(t, sizeof t, "%.2f", v);
            return t;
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

        /// A name written over the picture, legible on any fill (a white halo).
        std::string label(double x, double y, const std::string &text, double size, const std::string &colour = "#000")
        {
            return "<text class=\"label\" x=\"" + fmt(x) + "\" y=\"" + fmt(y) + "\" text-anchor=\"middle\" font-size=\"" +
                   fmt(size) + "\" " + labelHaloAttrs() + " fill=\"" + colour + "\">" + escape(text) + "</text>";
        }

        /// A round length (1, 2 or 5 × 10^k m) near a fifth of the picture's width.
        double scaleBarLength(double widthMetres)
        {
            const double target = widthMetres / 5.0, ten = std::pow(10.0, std::floor(std::log10(target)));
            double best = ten;
            for (double m : {2.0, 5.0})
                if (m * ten <= target)
                    best = m * ten;
            return best;
        }

        std::string lengthText(double metres)
        {
            char t[32];
            if (metres >= 1.0)
                std::snprintf(t, sizeof t, "%g m", metres);
            else
                std::snprintf(t, sizeof t, "%g cm", metres * 100.0);
            return t;
        }
    }  // namespace

    std::string escape(const std::string &s)
    {
        std::string out;
        for (char c : s)
            out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
        return out;
    }

    std::string sceneSvg(const Input &in, Layers layers)
    {
        const json &g = in.geometry;
        const double x0 = g["workspace"]["min"][0], y0 = g["workspace"]["min"][1];
        const double x1 = g["workspace"]["max"][0], y1 = g["workspace"]["max"][1];
        const double scale = pictureScale(g);
        const Frame f{x0, y1, scale};
        const double width = (x1 - x0) * scale, height = (y1 - y0) * scale;
        const bool hasPath = in.solution.is_object() && in.solution.contains("path");
        // The animation page draws the objects, their regions, the robot and its path itself,
        // moving; the still picture under it leaves them out, but its legend names them.
        const bool still = layers == Layers::All;
        std::ostringstream o, skipped;
        std::ostream &moving = still ? static_cast<std::ostream &>(o) : skipped;
        MarkKinds marks;

        if (in.solution.is_object() && in.solution.contains("tree"))
        {
            marks.insert("tree");
            o << "<g id=\"tree\" data-mark=\"tree\" stroke=\"" << kTreeColour << "\" stroke-width=\"0.6\">\n";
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
        {
            marks.insert("fixed");
            o << "<g id=\"fixed-" << escape(fx["name"]) << "\" data-mark=\"fixed\"><title>" << escape(fx["name"])
              << " (fixed)</title>" << shapeAt(f, fx["shape"], fx["pose"], std::string("fill=\"") + kFixedColour + "\"")
              << "</g>\n";
        }

        const std::vector<std::string> colours = objectColours(movableNames(g));
        std::ostringstream labels;  // drawn last, over the path, so that every name stays legible
        std::ostream &movingLabels = still ? static_cast<std::ostream &>(labels) : skipped;

        // mRegions at the start: active filled, switched off hatched.
        const json &objects = in.knowledge["objects"];
        const json &kappa = in.knowledge["kappa_at_start"]["objects"];
        for (std::size_t i = 0; i < objects.size(); ++i)
        {
            const json &pose = g["movable"][i]["pose"];
            for (std::size_t r = 0; r < objects[i]["regions"].size(); ++r)
            {
                const bool active = kappa[i]["regions_active"][r].get<bool>();
                const std::string kind = active ? "region-active" : "region-off";
                marks.insert(kind);
                const std::string id = "region-" + objects[i]["name"].get<std::string>() + "-" + std::to_string(r);
                moving << "<g id=\"" << escape(id) << "\" data-mark=\"" << kind << "\" class=\""
                       << (active ? "active" : "inactive") << "\"><title>" << escape(objects[i]["name"]) << " mRegion "
                       << r << (active ? " (active)" : " (switched off)") << "</title>"
                       << shapeAt(f, json{{"polygon", objects[i]["regions"][r]["polygon"]}}, pose, regionAttrs(active))
                       << "</g>\n";
            }
        }

        // Places objects must get to, each in its object's colour and named after it.
        const json &goal = g["goal"];
        if (goal.contains("place"))
            for (const json &p : goal["place"])
            {
                std::size_t index = 0;
                while (index < g["movable"].size() && g["movable"][index]["name"] != p["object"])
                    ++index;
                const std::string colour = index < colours.size() ? colours[index] : "#555555", name = p["object"];
                const double cx = f.px(p["position"][0]), cy = f.py(p["position"][1]);
                const double r = std::max(3.0, p["tolerance"].get<double>() * scale);
                marks.insert("place");
                o << "<g class=\"place\" data-mark=\"place\"><title>place of " << escape(name) << "</title><circle cx=\""
                  << fmt(cx) << "\" cy=\"" << fmt(cy) << "\" r=\"" << fmt(r) << "\" fill=\"" << colour
                  << "\" fill-opacity=\"0.15\" stroke=\"" << colour << "\" stroke-width=\"2\" stroke-dasharray=\"6 3\"/>"
                  << "</g>\n";
                labels << label(cx, cy - r - 4, name, 11, colour) << "\n";
            }

        // The robot's goal, at the start pose of the object it may be attached to.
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
        {
            marks.insert("goal");
            const double r = std::max(3.0, goal["tolerance"].get<double>() * scale);
            o << "<g id=\"goal\" data-mark=\"goal\"><title>goal</title><circle cx=\"" << fmt(f.px(gx)) << "\" cy=\""
              << fmt(f.py(gy)) << "\" r=\"" << fmt(r) << "\" fill=\"" << kGoalColour << "\" fill-opacity=\"0.25\" stroke=\""
              << kGoalColour << "\" stroke-width=\"2\"/></g>\n";
            labels << label(f.px(gx), f.py(gy) - r - 4, "goal", 11, kGoalColour) << "\n";
        }

        // Objects: each in its own colour, the class by its outline, its name on it; with a
        // path, the way it went (dashed) and where it ended (dashed outline).
        for (std::size_t i = 0; i < g["movable"].size(); ++i)
        {
            const json &m = g["movable"][i];
            const std::string name = m["name"], colour = colours[i];
            const std::string drawn =
                drawnClass(objects[i].value("classification", "free"), kappa[i].value("class_now", "free"));
            marks.insert("object-" + drawn);
            moving << "<g id=\"object-" << escape(name) << "\" data-mark=\"object-" << drawn << "\"><title>" << escape(name)
                   << " (" << escape(kappa[i].value("class_now", "free")) << ")</title>"
                   << shapeAt(f, m["shape"], m["pose"], "fill=\"" + colour + "\" fill-opacity=\"0.85\" " + classOutline(drawn))
                   << "</g>\n";
            if (hasPath && still && objectMoves(in.solution["path"], name))
            {
                marks.insert("object-trajectory");
                marks.insert("object-end");
                const json &path = in.solution["path"];
                moving << "<polyline data-mark=\"object-trajectory\" fill=\"none\" stroke=\"" << colour
                       << "\" stroke-width=\"2\" stroke-dasharray=\"4 3\" points=\"";
                for (const json &s : path)
                    moving << fmt(f.px(s["objects"][name][0])) << "," << fmt(f.py(s["objects"][name][1])) << " ";
                moving << "\"/><g data-mark=\"object-end\">"
                       << shapeAt(f, m["shape"], path.back()["objects"][name],
                                  "fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"2\" stroke-dasharray=\"5 3\"")
                       << "</g>\n";
            }
            movingLabels << label(f.px(m["pose"][0]), f.py(m["pose"][1]) + 4, name, labelSize(m["shape"], name, scale))
                         << "\n";
        }

        marks.insert(still ? "robot-start" : "robot");
        moving << "<g id=\"robot-start\" data-mark=\"robot-start\"><title>start</title>";
        for (const json &b : g["robot"]["bodies"])
            moving << shapeAt(f, b["shape"], b["pose"],
                              std::string("fill=\"") + kRobotStartFill + "\" stroke=\"" + kRobotOutline + "\"");
        moving << "</g>\n";
        if (hasPath)
        {
            const json &path = in.solution["path"];
            moving << "<g id=\"robot-path\" stroke-width=\"2.5\" fill=\"none\">\n";
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
            {
                const std::string location = path[i].value("location", "move");
                marks.insert("path-" + location);
                moving << "<line data-mark=\"path-" << location << "\" x1=\"" << fmt(f.px(path[i]["robot"][0]))
                       << "\" y1=\"" << fmt(f.py(path[i]["robot"][1])) << "\" x2=\"" << fmt(f.px(path[i + 1]["robot"][0]))
                       << "\" y2=\"" << fmt(f.py(path[i + 1]["robot"][1])) << "\" stroke=\"" << locationColour(location)
                       << "\"/>\n";
            }
            if (still)
                marks.insert("robot-end");
            moving << "</g>\n<g id=\"robot-end\" data-mark=\"robot-end\"><title>end</title>";
            const json &end = path.back()["robot_bodies"];
            for (std::size_t b = 0; b < g["robot"]["bodies"].size(); ++b)
                moving << shapeAt(f, g["robot"]["bodies"][b]["shape"], end[b],
                                  std::string("fill=\"") + kRobotEndFill + "\" fill-opacity=\"0.6\" stroke=\"" +
                                      kRobotOutline + "\"");
            moving << "</g>\n";
        }
        o << "<g id=\"labels\">\n" << labels.str() << "</g>\n";

        // The legend: one entry for each kind of mark drawn, in rows as wide as the picture.
        std::ostringstream legend;
        legend << "<g id=\"legend\">\n";
        double lx = 8, ly = height + 22;
        for (const std::string &kind : legendOrder(marks))
        {
            double w = 0.0;
            std::string entry = legendEntry(kind, lx, ly, w);
            if (lx > 8 && lx + w > width - 8)
            {
                lx = 8, ly += 20;
                entry = legendEntry(kind, lx, ly, w);
            }
            legend << entry;
            lx += w;
        }
        legend << "</g>\n";
        // The caption on the next row, and the scale bar at its right end.
        ly += 26;
        if (in.solution.is_object())
            legend << "<text id=\"caption\" x=\"8\" y=\"" << fmt(ly) << "\">"
                   << escape(g["name"].get<std::string>() + ": " + in.solution.value("mode", "") + "-" +
                             in.solution.value("planner", "") + ", seed " + std::to_string(in.solution.value("seed", 0)) +
                             (in.solution.value("exact", false) ? ", solved" : ", not solved") + ", power " +
                             fmt(in.solution.value("power", 0.0)) + " W")
                   << "</text>\n";
        const double bar = scaleBarLength(x1 - x0), barPx = bar * scale, bx = width - 12 - barPx;
        legend << "<g id=\"scale-bar\" data-length=\"" << bar << "\" stroke=\"#000\" stroke-width=\"1.5\"><line x1=\""
               << fmt(bx) << "\" y1=\"" << fmt(ly - 4) << "\" x2=\"" << fmt(bx + barPx) << "\" y2=\"" << fmt(ly - 4)
               << "\"/><line x1=\"" << fmt(bx) << "\" y1=\"" << fmt(ly - 9) << "\" x2=\"" << fmt(bx) << "\" y2=\""
               << fmt(ly + 1) << "\"/><line x1=\"" << fmt(bx + barPx) << "\" y1=\"" << fmt(ly - 9) << "\" x2=\""
               << fmt(bx + barPx) << "\" y2=\"" << fmt(ly + 1) << "\"/><text x=\"" << fmt(bx - 6) << "\" y=\"" << fmt(ly)
               << "\" stroke=\"none\" text-anchor=\"end\">" << lengthText(bar) << "</text></g>\n";
        const double total = ly + 14;

        std::ostringstream svg;
        svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
            << fmt(width) << "\" height=\"" << fmt(total) << "\" viewBox=\"0 0 " << fmt(width) << " " << fmt(total)
            << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
            << "<defs><pattern id=\"hatch\" width=\"6\" height=\"6\" patternUnits=\"userSpaceOnUse\" "
               "patternTransform=\"rotate(45)\"><line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#888\" "
               "stroke-width=\"1.5\"/></pattern></defs>\n"
            << "<rect id=\"workspace\" width=\"" << fmt(width) << "\" height=\"" << fmt(height) << "\" data-width-m=\""
            << (x1 - x0) << "\" fill=\"#fafafa\" stroke=\"#000\"/>\n"
            << o.str() << legend.str() << "</svg>\n";
        return svg.str();
    }

    double labelSize(const json &shape, const std::string &name, double scale)
    {
        double radius = 0.0;
        if (shape.contains("circle"))
            radius = shape["circle"].get<double>();
        else
            for (const json &v : shape["polygon"])
                radius = std::max(radius, std::hypot(v[0].get<double>(), v[1].get<double>()));
        const double fit = 1.8 * radius * scale / (0.6 * static_cast<double>(std::max<std::size_t>(name.size(), 1)));
        return std::clamp(fit, 7.0, 11.0);
    }

    bool objectMoves(const json &path, const std::string &name)
    {
        const json &a = path.front()["objects"][name];
        for (const json &s : path)
        {
            const json &b = s["objects"][name];
            if (std::hypot(b[0].get<double>() - a[0].get<double>(), b[1].get<double>() - a[1].get<double>()) > 1e-3 ||
                std::fabs(b[2].get<double>() - a[2].get<double>()) > 1e-2)
                return true;
        }
        return false;
    }

    std::vector<std::string> movableNames(const json &geometry)
    {
        std::vector<std::string> names;
        for (const json &m : geometry["movable"])
            names.push_back(m["name"]);
        return names;
    }

    double pictureScale(const json &geometry)
    {
        const json &w = geometry["workspace"];
        const double dx = w["max"][0].get<double>() - w["min"][0].get<double>();
        const double dy = w["max"][1].get<double>() - w["min"][1].get<double>();
        return 900.0 / std::max(dx, dy);
    }
}  // namespace cli::render
