// A self-contained page (no network, no external scripts or fonts) that plays
// the replayed trajectory in real time: play/pause, a time slider, and the
// reasoning's location class along the way.
#include <algorithm>
#include <sstream>

#include "render.hpp"

namespace cli::render
{
    namespace
    {
        using nlohmann::json;

        /// JSON safe inside a <script> element.
        std::string scriptSafe(const std::string &s)
        {
            std::string out;
            for (std::size_t i = 0; i < s.size(); ++i)
            {
                if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/')
                    out += "<\\";
                else
                    out += s[i];
            }
            return out;
        }

        const char *kScript = R"JS(
const data = JSON.parse(document.getElementById('kpmp-data').textContent);
const svg = document.querySelector('#view svg');
const NS = 'http://www.w3.org/2000/svg';
const f = data.frame, path = data.path, g = data.geometry;
const px = x => (x - f.x0) * f.scale, py = y => (f.y1 - y) * f.scale;
function place(el, shape, pose) {
  const [x, y, t] = pose, c = Math.cos(t), s = Math.sin(t);
  if (shape.circle !== undefined) { el.setAttribute('cx', px(x)); el.setAttribute('cy', py(y)); return; }
  el.setAttribute('points', shape.polygon.map(([lx, ly]) =>
    px(x + c * lx - s * ly) + ',' + py(y + s * lx + c * ly)).join(' '));
}
function make(shape, fill) {
  const el = document.createElementNS(NS, shape.circle !== undefined ? 'circle' : 'polygon');
  if (shape.circle !== undefined) el.setAttribute('r', shape.circle * f.scale);
  el.setAttribute('fill', fill); el.setAttribute('stroke', '#000'); el.setAttribute('fill-opacity', '0.9');
  return el;
}
const layer = document.createElementNS(NS, 'g'); layer.setAttribute('id', 'moving'); svg.appendChild(layer);
const trail = document.createElementNS(NS, 'polyline');
trail.setAttribute('fill', 'none'); trail.setAttribute('stroke', '#1f9e89'); trail.setAttribute('stroke-width', '2');
layer.appendChild(trail);
const objects = g.movable.map(m => { const el = make(m.shape, data.colours[m.name]); layer.appendChild(el); return [m, el]; });
const bodies = g.robot.bodies.map(b => { const el = make(b.shape, b.tool ? '#444' : '#999'); layer.appendChild(el); return [b, el]; });
const slider = document.getElementById('time'), clock = document.getElementById('clock');
const where = document.getElementById('where'), button = document.getElementById('play');
slider.max = path.length - 1;
function show(i) {
  const s = path[i];
  for (const [m, el] of objects) place(el, m.shape, s.objects[m.name]);
  bodies.forEach(([b, el], k) => place(el, b.shape, s.robot_bodies[k]));
  trail.setAttribute('points', path.slice(0, i + 1).map(p => px(p.robot[0]) + ',' + py(p.robot[1])).join(' '));
  clock.textContent = s.t.toFixed(1) + ' s';
  const loc = s.location || 'end';
  where.textContent = loc + (s.range ? ' [' + s.range[0].toFixed(1) + ', ' + s.range[1].toFixed(1) + '] N' : '') +
    (s.contact ? ', touching ' + s.contact : '');
  where.className = loc;
  slider.value = i;
}
let playing = false, start = 0, from = 0;
function frame(now) {
  if (!playing) return;
  const t = path[from].t + (now - start) / 1000;
  let i = from; while (i + 1 < path.length && path[i + 1].t <= t) i++;
  show(i);
  if (i + 1 >= path.length) { playing = false; button.textContent = 'Play'; return; }
  requestAnimationFrame(frame);
}
button.addEventListener('click', () => {
  playing = !playing; button.textContent = playing ? 'Pause' : 'Play';
  if (playing) { from = +slider.value >= path.length - 1 ? 0 : +slider.value; start = performance.now(); requestAnimationFrame(frame); }
});
slider.addEventListener('input', () => { playing = false; button.textContent = 'Play'; show(+slider.value); });
show(0);
document.body.dataset.ready = 'yes';
)JS";
    }  // namespace

    std::string animationHtml(const Input &in)
    {
        const json &g = in.geometry;
        const double x0 = g["workspace"]["min"][0], y0 = g["workspace"]["min"][1];
        const double x1 = g["workspace"]["max"][0], y1 = g["workspace"]["max"][1];
        const double scale = 900.0 / std::max(x1 - x0, y1 - y0);
        // The still parts (walls, mRegions at the start, goal) come from the scene picture.
        Input still{in.geometry, in.knowledge, json()};
        std::string svg = sceneSvg(still);
        svg = svg.substr(svg.find("<svg"));
        json colours = json::object();
        const json &objects = in.knowledge["objects"];
        const json &kappa = in.knowledge["kappa_at_start"]["objects"];
        for (std::size_t i = 0; i < objects.size(); ++i)
        {
            const std::string c = objects[i].value("classification", "free");
            colours[objects[i]["name"].get<std::string>()] =
                c == "fixed" ? "#999999" : c == "too_heavy" ? "#7b3294"
                                       : kappa[i].value("class_now", c) == "constrained" ? "#e6b800" : "#1f77b4";
        }
        const json data = {{"frame", {{"x0", x0}, {"y1", y1}, {"scale", scale}}},
                           {"geometry", g},
                           {"colours", colours},
                           {"path", in.solution["path"]}};
        const std::string title = g["name"].get<std::string>() + ": " + in.solution.value("mode", "") + "-" +
                                  in.solution.value("planner", "") + ", seed " + std::to_string(in.solution.value("seed", 0));
        std::ostringstream o;
        o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>kpmp: " << title
          << "</title>\n<style>body{font-family:sans-serif;margin:16px}#controls{margin:8px 0}#time{width:60%}"
             "#where{margin-left:12px;font-weight:bold}.contact{color:#d62728}.interaction{color:#ff7f0e}"
             ".move{color:#1f9e89}.plain{color:#555}</style></head>\n<body>\n<h2>"
          << title << "</h2>\n<div id=\"controls\"><button id=\"play\">Play</button> <input id=\"time\" type=\"range\" "
                      "min=\"0\" value=\"0\"> <span id=\"clock\"></span><span id=\"where\"></span></div>\n<div id=\"view\">"
          << svg << "</div>\n<script id=\"kpmp-data\" type=\"application/json\">" << scriptSafe(data.dump())
          << "</script>\n<script>" << kScript << "</script>\n</body></html>\n";
        return o.str();
    }
}  // namespace cli::render
