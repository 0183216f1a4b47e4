// SVG charts like the paper's figures, written by hand: a few rectangles,
// lines and labels need no plotting library.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "reports.hpp"

namespace cli::bench
{
    namespace
    {
        constexpr int kWidth = 820, kHeight = 420, kLeft = 80, kRight = 220, kTop = 50, kBottom = 60;
        const char *const kColours[] = {"#1f6fb4", "#e8822a", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"};

        std::string escape(const std::string &s)
        {
            std::string out;
            for (char c : s)
                out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
            return out;
        }

        std::string num(double v)
        {
            char text[32];
            std::snprintf(text, sizeof text, std::fabs(v) >= 100 ? "%.0f" : "%.3g", v);
            return text;
        }

        void header(std::ostream &o, const std::string &title, const std::string &subtitle)
        {
            o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
              << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
              << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
              << "<text x=\"" << kWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << escape(title)
              << "</text>\n"
              << "<text x=\"" << kWidth / 2 << "\" y=\"38\" text-anchor=\"middle\" fill=\"#555\">" << escape(subtitle)
              << "</text>\n";
        }

        void legend(std::ostream &o, const std::vector<std::string> &names)
        {
            for (std::size_t i = 0; i < names.size(); ++i)
            {
                const int y = kTop + 10 + static_cast<int>(i) * 20;
                o << "<rect x=\"" << kWidth - kRight + 15 << "\" y=\"" << y << "\" width=\"12\" height=\"12\" fill=\""
                  << kColours[i % 7] << "\"/>\n<text x=\"" << kWidth - kRight + 32 << "\" y=\"" << y + 10 << "\">"
                  << escape(names[i]) << "</text>\n";
            }
        }

        void axes(std::ostream &o, const std::string &yLabel)
        {
            o << "<line x1=\"" << kLeft << "\" y1=\"" << kTop << "\" x2=\"" << kLeft << "\" y2=\"" << kHeight - kBottom
              << "\" stroke=\"black\"/>\n<line x1=\"" << kLeft << "\" y1=\"" << kHeight - kBottom << "\" x2=\""
              << kWidth - kRight << "\" y2=\"" << kHeight - kBottom << "\" stroke=\"black\"/>\n"
              << "<text transform=\"translate(18," << (kTop + kHeight - kBottom) / 2
              << ") rotate(-90)\" text-anchor=\"middle\">" << escape(yLabel) << "</text>\n";
        }
    }  // namespace

    void writeBarChart(const std::string &path, const std::string &title, const std::string &unit, const Settings &s,
                       const std::vector<RunResult> &results, std::size_t scene,
                       double (*measure)(const std::vector<const RunResult *> &runs))
    {
        std::vector<std::vector<double>> values;  // [planner][mode]
        double top = 0.0;
        for (const std::string &planner : s.planners)
        {
            values.emplace_back();
            for (const std::string &mode : s.modes)
            {
                const double v = measure(select(results, scene, planner, mode));
                values.back().push_back(v);
                if (std::isfinite(v))
                    top = std::max(top, v);
            }
        }
        top = top > 0.0 ? top * 1.1 : 1.0;
        std::ostringstream o;
        header(o, title + " (" + s.sceneNames[scene] + ")",
               std::to_string(s.runs) + " runs per planner and mode, " + num(s.timeLimit) + " s limit");
        axes(o, unit);
        const int plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
        const double groupW = static_cast<double>(plotW) / s.planners.size();
        const double barW = groupW * 0.7 / s.modes.size();
        for (int t = 0; t <= 4; ++t)
        {
            const double v = top * t / 4.0;
            const double y = kHeight - kBottom - plotH * t / 4.0;
            o << "<line x1=\"" << kLeft - 4 << "\" y1=\"" << y << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << y
              << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
              << num(v) << "</text>\n";
        }
        for (std::size_t p = 0; p < s.planners.size(); ++p)
        {
            const double gx = kLeft + groupW * p + groupW * 0.15;
            for (std::size_t m = 0; m < s.modes.size(); ++m)
            {
                const double v = values[p][m];
                const double h = std::isfinite(v) ? plotH * v / top : 0.0;
                const double x = gx + barW * m;
                o << "<rect x=\"" << x << "\" y=\"" << kHeight - kBottom - h << "\" width=\"" << barW * 0.95
                  << "\" height=\"" << h << "\" fill=\"" << kColours[m % 7] << "\"><title>"
                  << escape(label(s.modes[m], s.planners[p])) << ": " << (std::isfinite(v) ? num(v) : "no data")
                  << "</title></rect>\n<text x=\"" << x + barW / 2 << "\" y=\"" << kHeight - kBottom - h - 4
                  << "\" text-anchor=\"middle\" font-size=\"10\">" << (std::isfinite(v) ? num(v) : "-") << "</text>\n";
            }
            o << "<text x=\"" << kLeft + groupW * (p + 0.5) << "\" y=\"" << kHeight - kBottom + 18
              << "\" text-anchor=\"middle\">" << escape(s.planners[p]) << "</text>\n";
        }
        legend(o, s.modes);
        o << "</svg>\n";
        std::ofstream(path) << o.str();
    }

    void writePowerAlongPathChart(const std::string &path, const Settings &s, const std::vector<RunResult> &results,
                                  std::size_t scene)
    {
        struct Series
        {
            std::string name;
            const RunResult *run;
        };
        std::vector<Series> series;
        double tMax = 0.0, pMax = 1.0;
        constexpr double kFloor = 0.01;  // W: log scale needs a floor; idle steps sit on it
        for (const std::string &mode : s.modes)
            for (const std::string &planner : s.planners)
            {
                const RunResult *best = nullptr;
                for (const RunResult *r : select(results, scene, planner, mode))
                    if (r->m.exact && (!best || r->m.power < best->m.power))
                        best = r;
                if (!best)
                    continue;
                series.push_back({label(mode, planner), best});
                tMax = std::max(tMax, best->m.path_duration_s);
                for (double p : best->stepPower)
                    pMax = std::max(pMax, std::fabs(p));
            }
        std::ostringstream o;
        header(o, "Power along the best path (" + s.sceneNames[scene] + ")",
               "|f.d|/dt per step of each configuration's lowest-power solved run, log scale");
        axes(o, "power (W, log)");
        const int plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
        const double lo = std::log10(kFloor), hi = std::ceil(std::log10(pMax));
        tMax = tMax > 0.0 ? tMax : 1.0;
        for (int e = static_cast<int>(lo); e <= static_cast<int>(hi); ++e)
        {
            const double y = kHeight - kBottom - plotH * (e - lo) / (hi - lo);
            o << "<line x1=\"" << kLeft - 4 << "\" y1=\"" << y << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << y
              << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e"
              << e << "</text>\n";
        }
        for (int t = 0; t <= 5; ++t)
            o << "<text x=\"" << kLeft + plotW * t / 5.0 << "\" y=\"" << kHeight - kBottom + 18
              << "\" text-anchor=\"middle\">" << num(tMax * t / 5.0) << " s</text>\n";
        std::vector<std::string> names;
        for (std::size_t i = 0; i < series.size(); ++i)
        {
            const RunResult &r = *series[i].run;
            o << "<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"" << kColours[i % 7] << "\" points=\"";
            double t = 0.0;  // steps last as long as they were held
            for (std::size_t k = 0; k < r.stepPower.size() && k < r.stepDuration.size(); ++k)
            {
                const double p = std::max(std::fabs(r.stepPower[k]), kFloor);
                o << kLeft + plotW * (t + 0.5 * r.stepDuration[k]) / tMax << ","
                  << kHeight - kBottom - plotH * (std::log10(p) - lo) / (hi - lo) << " ";
                t += r.stepDuration[k];
            }
            o << "\"><title>" << escape(series[i].name) << ": P = " << num(r.m.power) << " W</title></polyline>\n";
            names.push_back(series[i].name + " (" + num(r.m.power) + " W)");
        }
        legend(o, names);
        if (series.empty())
            o << "<text x=\"" << kWidth / 2 << "\" y=\"" << kHeight / 2 << "\" text-anchor=\"middle\">no solved run</text>\n";
        o << "</svg>\n";
        std::ofstream(path) << o.str();
    }
}  // namespace cli::bench
