// SVG charts like the paper's figures, written by hand: a few rectangles,
// lines and labels need no plotting library.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "png_export.hpp"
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

        /// A round step for about four ticks up to `top`: 1, 2 or 5 times a power of ten.
        double roundStep(double top)
        {
            const double raw = top / 4.0, ten = std::pow(10.0, std::floor(std::log10(raw)));
            for (double m : {1.0, 2.0, 5.0})
                if (m * ten >= raw)
                    return m * ten;
            return 10.0 * ten;
        }

        /// The quartile q (0.25, 0.75) of `v`, linearly interpolated; NaN when empty.
        double quartile(std::vector<double> v, double q)
        {
            if (v.empty())
                return std::nan("");
            std::sort(v.begin(), v.end());
            const double at = q * static_cast<double>(v.size() - 1);
            const std::size_t i = static_cast<std::size_t>(at);
            return i + 1 < v.size() ? v[i] + (at - i) * (v[i + 1] - v[i]) : v[i];
        }

        /// The chart as `path` (.svg) and beside it as .png; a PNG that cannot be made is said, not fatal.
        void writeChart(const std::string &path, const std::string &svg)
        {
            std::ofstream(path) << svg;
            const std::string png = path.substr(0, path.size() - 4) + ".png";
            std::string error;
            if (!writePng(svg, png, error))
                std::fprintf(stderr, "kpmp bench: no %s: %s\n", png.c_str(), error.c_str());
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
                       double (*measure)(const std::vector<const RunResult *> &runs),
                       std::vector<double> (*spread)(const std::vector<const RunResult *> &runs))
    {
        std::vector<std::vector<double>> values, low, high;  // [planner][mode]
        double top = 0.0;
        for (const std::string &planner : s.planners)
        {
            values.emplace_back(), low.emplace_back(), high.emplace_back();
            for (const std::string &mode : s.modes)
            {
                const auto runs = select(results, scene, planner, mode);
                const double v = measure(runs);
                values.back().push_back(v);
                const std::vector<double> each = spread ? spread(runs) : std::vector<double>{};
                low.back().push_back(quartile(each, 0.25));
                high.back().push_back(quartile(each, 0.75));
                for (double x : {v, high.back().back()})
                    if (std::isfinite(x))
                        top = std::max(top, x);
            }
        }
        // The axis ends at a round tick above the tallest bar or whisker.
        const double tallest = top > 0.0 ? top : 1.0;
        const double step = roundStep(tallest);
        const int ticks = std::max(1, static_cast<int>(std::ceil(tallest / step - 1e-9)));
        top = step * ticks;
        std::ostringstream o;
        header(o, title + " (" + s.sceneNames[scene] + ")",
               std::to_string(s.runs) + " runs per planner and mode, " + num(s.timeLimit) + " s limit" +
                   (spread ? "; whiskers: the runs' interquartile range" : ""));
        axes(o, unit);
        const int plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
        const double groupW = static_cast<double>(plotW) / s.planners.size();
        const double barW = groupW * 0.7 / s.modes.size();
        for (int t = 0; t <= ticks; ++t)
        {
            const double v = step * t;
            const double y = kHeight - kBottom - plotH * v / top;
            o << "<line x1=\"" << kLeft - 4 << "\" y1=\"" << y << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << y
              << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
              << num(v) << "</text>\n";
        }
        o << "<text x=\"" << kLeft + plotW / 2 << "\" y=\"" << kHeight - 12 << "\" text-anchor=\"middle\">planner</text>\n";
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
                if (std::isfinite(low[p][m]) && std::isfinite(high[p][m]))
                {
                    const double cx = x + barW * 0.475;
                    const double y0 = kHeight - kBottom - plotH * low[p][m] / top;
                    const double y1 = kHeight - kBottom - plotH * high[p][m] / top;
                    o << "<path class=\"whisker\" d=\"M" << cx << "," << y0 << "V" << y1 << "M" << cx - 4 << "," << y0
                      << "h8M" << cx - 4 << "," << y1 << "h8\" stroke=\"#333\" fill=\"none\"/>\n";
                }
            }
            o << "<text x=\"" << kLeft + groupW * (p + 0.5) << "\" y=\"" << kHeight - kBottom + 18
              << "\" text-anchor=\"middle\">" << escape(s.planners[p]) << "</text>\n";
        }
        legend(o, s.modes);
        o << "</svg>\n";
        writeChart(path, o.str());
    }

    void writePowerAlongPathChart(const std::string &path, const Settings &s, const std::vector<RunResult> &results,
                                  std::size_t scene)
    {
        // One panel per planner, its modes' lowest-power solved paths in it: a panel of every
        // configuration's lines at once was unreadable.
        constexpr double kFloor = 0.01;  // W: log scale needs a floor; idle steps sit on it
        constexpr int kPanelH = 220, kGap = 50;
        struct Series
        {
            std::size_t mode;
            const RunResult *run;
        };
        std::vector<std::vector<Series>> panels(s.planners.size());
        double tMax = 0.0, pMax = 1.0;
        for (std::size_t p = 0; p < s.planners.size(); ++p)
            for (std::size_t m = 0; m < s.modes.size(); ++m)
            {
                const RunResult *best = nullptr;
                for (const RunResult *r : select(results, scene, s.planners[p], s.modes[m]))
                    if (r->m.exact && (!best || r->m.power < best->m.power))
                        best = r;
                if (!best)
                    continue;
                panels[p].push_back({m, best});
                tMax = std::max(tMax, best->m.path_duration_s);
                for (double v : best->stepPower)
                    pMax = std::max(pMax, std::fabs(v));
            }
        const int height = kTop + static_cast<int>(s.planners.size()) * (kPanelH + kGap) + 10;
        std::ostringstream o;
        o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << height
          << "\" viewBox=\"0 0 " << kWidth << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
          << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
          << "<text x=\"" << kWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">Power along the best path ("
          << escape(s.sceneNames[scene]) << ")</text>\n<text x=\"" << kWidth / 2
          << "\" y=\"38\" text-anchor=\"middle\" fill=\"#555\">|f.d|/dt per step of each mode's lowest-power solved run, "
             "log scale; one panel per planner</text>\n";
        const int plotW = kWidth - kLeft - kRight;
        const double lo = std::log10(kFloor), hi = std::ceil(std::log10(pMax));
        const double tStep = roundStep(tMax > 0.0 ? tMax : 1.0);
        const double tEnd = tStep * std::ceil((tMax > 0.0 ? tMax : 1.0) / tStep - 1e-9);
        for (std::size_t p = 0; p < panels.size(); ++p)
        {
            const int top = kTop + static_cast<int>(p) * (kPanelH + kGap), bottom = top + kPanelH;
            o << "<g class=\"panel\" id=\"panel-" << escape(s.planners[p]) << "\">\n<text x=\"" << kLeft << "\" y=\""
              << top - 6 << "\" font-weight=\"bold\">" << escape(s.planners[p]) << "</text>\n"
              << "<line x1=\"" << kLeft << "\" y1=\"" << top << "\" x2=\"" << kLeft << "\" y2=\"" << bottom
              << "\" stroke=\"black\"/>\n<line x1=\"" << kLeft << "\" y1=\"" << bottom << "\" x2=\"" << kLeft + plotW
              << "\" y2=\"" << bottom << "\" stroke=\"black\"/>\n<text transform=\"translate(18," << (top + bottom) / 2
              << ") rotate(-90)\" text-anchor=\"middle\">step power (W)</text>\n<text x=\"" << kLeft + plotW / 2
              << "\" y=\"" << bottom + 32 << "\" text-anchor=\"middle\">time along the path (s)</text>\n";
            for (int e = static_cast<int>(lo); e <= static_cast<int>(hi); ++e)
            {
                const double y = bottom - kPanelH * (e - lo) / (hi - lo);
                o << "<line x1=\"" << kLeft - 4 << "\" y1=\"" << y << "\" x2=\"" << kLeft + plotW << "\" y2=\"" << y
                  << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
                  << num(std::pow(10.0, e)) << "</text>\n";
            }
            for (double t = 0.0; t <= tEnd + 1e-9; t += tStep)
                o << "<text x=\"" << kLeft + plotW * t / tEnd << "\" y=\"" << bottom + 16
                  << "\" text-anchor=\"middle\">" << num(t) << "</text>\n";
            for (std::size_t i = 0; i < panels[p].size(); ++i)
            {
                const RunResult &r = *panels[p][i].run;
                const std::size_t m = panels[p][i].mode;
                o << "<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"" << kColours[m % 7] << "\" points=\"";
                double t = 0.0;  // steps last as long as they were held
                for (std::size_t k = 0; k < r.stepPower.size() && k < r.stepDuration.size(); ++k)
                {
                    const double v = std::max(std::fabs(r.stepPower[k]), kFloor);
                    o << kLeft + plotW * (t + 0.5 * r.stepDuration[k]) / tEnd << ","
                      << bottom - kPanelH * (std::log10(v) - lo) / (hi - lo) << " ";
                    t += r.stepDuration[k];
                }
                o << "\"><title>" << escape(label(s.modes[m], s.planners[p])) << ": P = " << num(r.m.power)
                  << " W</title></polyline>\n";
                const int y = top + 10 + static_cast<int>(i) * 20;
                o << "<rect x=\"" << kWidth - kRight + 15 << "\" y=\"" << y << "\" width=\"12\" height=\"12\" fill=\""
                  << kColours[m % 7] << "\"/>\n<text x=\"" << kWidth - kRight + 32 << "\" y=\"" << y + 10 << "\">"
                  << escape(s.modes[m]) << " (P " << num(r.m.power) << " W)</text>\n";
            }
            if (panels[p].empty())
                o << "<text x=\"" << kLeft + plotW / 2 << "\" y=\"" << (top + bottom) / 2
                  << "\" text-anchor=\"middle\">no solved run</text>\n";
            o << "</g>\n";
        }
        o << "</svg>\n";
        writeChart(path, o.str());
    }
}  // namespace cli::bench
