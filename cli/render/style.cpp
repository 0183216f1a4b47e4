#include "style.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

namespace cli::render
{
    namespace
    {
        // The path's location classes, each in its own colour: pushing is neither the fixed red
        // nor any object's colour.
        const char *kMoveColour = "#1f9e89", *kNearColour = "#ff7f0e", *kContactColour = "#e7298a",
                   *kPlainColour = "#555555";
        const char *kMarkGrey = "#555555";  // object marks in the legend (each object has its own colour)

        std::string num(double v)
        {
            char t[32];
            std::snprintf(t, sizeof t, "%.1f", v);
            return t;
        }

        enum class Swatch
        {
            Area,
            Line,
            Circle
        };

        struct Entry
        {
            Swatch swatch;
            std::string attrs;  // the swatch's SVG attributes, as the mark's
            const char *text;
        };

        const std::map<std::string, Entry> &entries()
        {
            static const std::map<std::string, Entry> table = {
                {"fixed", {Swatch::Area, std::string("fill=\"") + kFixedColour + "\"", "fixed object"}},
                {"tree", {Swatch::Line, std::string("stroke=\"") + kTreeColour + "\" stroke-width=\"1\"", "search tree"}},
                {"region-active", {Swatch::Area, regionAttrs(true), "mRegion, active at the start"}},
                {"region-off", {Swatch::Area, regionAttrs(false), "mRegion, switched off at the start"}},
                {"object-free", {Swatch::Area, "fill=\"#dddddd\" " + classOutline("free"), "free mObject (thin outline)"}},
                {"object-constrained",
                 {Swatch::Area, "fill=\"#dddddd\" " + classOutline("constrained"), "constrained mObject (dotted outline)"}},
                {"object-too_heavy",
                 {Swatch::Area, "fill=\"#dddddd\" " + classOutline("too_heavy"), "too heavy to push (red outline)"}},
                {"object-fixed",
                 {Swatch::Area, "fill=\"#dddddd\" " + classOutline("fixed"), "fixed by the ontology (red outline)"}},
                {"object-trajectory",
                 {Swatch::Line, std::string("stroke=\"") + kMarkGrey + "\" stroke-width=\"2\" stroke-dasharray=\"4 3\"",
                  "object's path (its colour)"}},
                {"object-end",
                 {Swatch::Area,
                  std::string("fill=\"none\" stroke=\"") + kMarkGrey + "\" stroke-width=\"2\" stroke-dasharray=\"5 3\"",
                  "object at the end"}},
                {"place",
                 {Swatch::Circle,
                  std::string("fill=\"") + kMarkGrey + "\" fill-opacity=\"0.15\" stroke=\"" + kMarkGrey +
                      "\" stroke-width=\"2\" stroke-dasharray=\"6 3\"",
                  "object's place (its colour)"}},
                {"goal",
                 {Swatch::Circle,
                  std::string("fill=\"") + kGoalColour + "\" fill-opacity=\"0.25\" stroke=\"" + kGoalColour +
                      "\" stroke-width=\"2\"",
                  "robot's goal"}},
                {"robot-start",
                 {Swatch::Area, std::string("fill=\"") + kRobotStartFill + "\" stroke=\"" + kRobotOutline + "\"",
                  "robot at the start"}},
                {"robot-end",
                 {Swatch::Area,
                  std::string("fill=\"") + kRobotEndFill + "\" fill-opacity=\"0.6\" stroke=\"" + kRobotOutline + "\"",
                  "robot at the end"}},
                {"robot", {Swatch::Area, movingRobotAttrs(), "robot"}},
                {"path-move", {Swatch::Line, std::string("stroke=\"") + kMoveColour + "\" stroke-width=\"2.5\"", "path: free space"}},
                {"path-interaction",
                 {Swatch::Line, std::string("stroke=\"") + kNearColour + "\" stroke-width=\"2.5\"", "path: near an mRegion"}},
                {"path-contact",
                 {Swatch::Line, std::string("stroke=\"") + kContactColour + "\" stroke-width=\"2.5\"", "path: pushing"}},
                {"path-plain",
                 {Swatch::Line, std::string("stroke=\"") + kPlainColour + "\" stroke-width=\"2.5\"",
                  "path (plain mode: no reasoning)"}},
            };
            return table;
        }
    }  // namespace

    std::vector<std::string> objectColours(const std::vector<std::string> &names)
    {
        static const std::map<std::string, std::string> kNamed = {
            {"red", "#e15759"},   {"blue", "#1f77b4"},  {"purple", "#9467bd"}, {"violet", "#9467bd"},
            {"yellow", "#e6b800"}, {"green", "#59a14f"}, {"orange", "#f28e2b"}, {"brown", "#8c564b"},
            {"pink", "#f7b6d2"},  {"grey", "#9a9a9a"},  {"gray", "#9a9a9a"},   {"black", "#333333"},
            {"white", "#f4f4f4"}, {"cyan", "#17becf"},  {"magenta", "#d45fb6"}};
        static const char *kPalette[] = {"#1f77b4", "#9467bd", "#8c564b", "#bcbd22", "#e6b800",
                                         "#393b79", "#9ecae1", "#c5b0d5", "#f7b6d2", "#6b6ecf"};
        // The colour words in each name, split at anything but letters.
        std::vector<std::set<std::string>> words(names.size());
        std::map<std::string, int> uses;
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            std::string word;
            for (std::size_t k = 0; k <= names[i].size(); ++k)
            {
                const char c = k < names[i].size() ? names[i][k] : ' ';
                if (std::isalpha(static_cast<unsigned char>(c)))
                    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                else if (!word.empty())
                {
                    if (kNamed.count(word) && words[i].insert(word).second)
                        ++uses[word];
                    word.clear();
                }
            }
        }
        std::vector<std::string> out(names.size());
        std::set<std::string> taken;
        for (std::size_t i = 0; i < names.size(); ++i)
            for (const std::string &w : words[i])
                if (uses[w] == 1 && out[i].empty() && !taken.count(kNamed.at(w)))
                    taken.insert(out[i] = kNamed.at(w));
        std::size_t next = 0, spread = 0;
        for (std::size_t i = 0; i < names.size(); ++i)
        {
            while (out[i].empty() && next < sizeof kPalette / sizeof kPalette[0])
                if (!taken.count(kPalette[next++]))
                    taken.insert(out[i] = kPalette[next - 1]);
            if (!out[i].empty())
                continue;
            // Hues 137.5° apart never repeat; they are mapped onto the hues far from the fixed
            // red and the green of goals and regions (35–95° and 170–330°), at three lightnesses.
            const double u = std::fmod(static_cast<double>(spread) * 0.381966 + 0.1, 1.0) * 220.0;
            const double hue = u < 60.0 ? 35.0 + u : 170.0 + (u - 60.0);
            char t[40];
            std::snprintf(t, sizeof t, "hsl(%.0f,60%%,%d%%)", hue, 45 + 12 * static_cast<int>(spread % 3));
            out[i] = t;
            ++spread;
        }
        return out;
    }

    const char *locationColour(const std::string &location)
    {
        return location == "contact" ? kContactColour : location == "interaction" ? kNearColour
                                                    : location == "plain"         ? kPlainColour
                                                                                  : kMoveColour;
    }

    std::string drawnClass(const std::string &classification, const std::string &classNow)
    {
        if (classification == "too_heavy" || classification == "fixed")
            return classification;
        return classNow == "constrained" ? "constrained" : "free";
    }

    std::string classOutline(const std::string &drawnClass)
    {
        if (drawnClass == "constrained")
            return "stroke=\"#000\" stroke-width=\"2.4\" stroke-dasharray=\"2 2\"";
        if (drawnClass == "too_heavy" || drawnClass == "fixed")
            return std::string("stroke=\"") + kFixedColour + "\" stroke-width=\"3\"";
        return "stroke=\"#000\" stroke-width=\"1.2\"";
    }

    std::vector<std::string> legendOrder(const MarkKinds &kinds)
    {
        static const char *kOrder[] = {"fixed",       "object-free",     "object-constrained", "object-too_heavy",
                                       "object-fixed", "region-active",  "region-off",         "object-trajectory",
                                       "object-end",  "place",           "goal",               "robot-start",
                                       "robot-end",   "robot",   "path-move",       "path-interaction",   "path-contact",
                                       "path-plain",  "tree"};
        std::vector<std::string> out;
        for (const char *k : kOrder)
            if (kinds.count(k))
                out.push_back(k);
        for (const std::string &k : kinds)  // kinds the order does not know come last, named "? kind"
            if (std::find(out.begin(), out.end(), k) == out.end())
                out.push_back(k);
        return out;
    }

    std::string regionAttrs(bool active)
    {
        return active ? std::string("fill=\"") + kGoalColour + "\" fill-opacity=\"0.18\" stroke=\"" + kGoalColour +
                            "\" stroke-width=\"0.8\""
                      : "fill=\"url(#hatch)\" stroke=\"#888\" stroke-width=\"0.8\"";
    }

    std::string movingRobotAttrs()
    {
        return std::string("fill=\"#999999\" stroke=\"") + kRobotOutline + "\"";
    }

    std::string labelHaloAttrs()
    {
        return "paint-order=\"stroke\" stroke=\"#fff\" stroke-width=\"3\"";
    }

    std::string legendEntry(const std::string &kind, double x, double y, double &width)
    {
        const auto it = entries().find(kind);
        const Entry entry = it != entries().end() ? it->second : Entry{Swatch::Area, "fill=\"none\"", nullptr};
        const std::string text = entry.text ? entry.text : "? " + kind;
        std::string swatch;
        switch (entry.swatch)
        {
            case Swatch::Area:
                swatch = "<rect x=\"" + num(x) + "\" y=\"" + num(y - 11) + "\" width=\"16\" height=\"12\" " + entry.attrs + "/>";
                break;
            case Swatch::Line:
                swatch = "<line x1=\"" + num(x) + "\" y1=\"" + num(y - 5) + "\" x2=\"" + num(x + 16) + "\" y2=\"" +
                         num(y - 5) + "\" " + entry.attrs + "/>";
                break;
            case Swatch::Circle:
                swatch = "<circle cx=\"" + num(x + 8) + "\" cy=\"" + num(y - 5) + "\" r=\"6\" " + entry.attrs + "/>";
                break;
        }
        width = 34.0 + 6.6 * static_cast<double>(text.size());
        return "<g data-legend=\"" + kind + "\">" + swatch + "<text x=\"" + num(x + 21) + "\" y=\"" + num(y) + "\">" +
               text + "</text></g>\n";
    }
}  // namespace cli::render
