// A self-contained page (no network, no external scripts or fonts) that plays
// the replayed trajectory in real time: play/pause, a time slider, and the
// reasoning's location class along the way.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "render.hpp"
#include "style.hpp"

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

        /// Every number in `v` to 0.1 mm (a tenth of a pixel at 900 px for 9 m and finer than
        /// any screen shows; it keeps a long plan's page small).
        void roundNumbers(json &v)
        {
            if (v.is_number_float())
                v = std::round(v.get<double>() * 1e4) / 1e4;
            else if (v.is_structured())
                for (json &x : v)
                    roundNumbers(x);
        }

        const char *kScript = R"JS(
const data = JSON.parse(document.getElementById('kpmp-data').textContent);
const svg = document.querySelector('#view svg');
const NS = 'http://www.w3.org/2000/svg';
const f = data.frame, path = data.path, g = data.geometry, style = data.style;
const px = x => (x - f.x0) * f.scale, py = y => (f.y1 - y) * f.scale;
// Styles come as SVG attribute text, the same the still picture is drawn with.
function attrs(el, text) { for (const m of text.matchAll(/([\w-]+)="([^"]*)"/g)) el.setAttribute(m[1], m[2]); }
function place(el, shape, pose) {
  const [x, y, t] = pose, c = Math.cos(t), s = Math.sin(t);
  if (shape.circle !== undefined) { el.setAttribute('cx', px(x)); el.setAttribute('cy', py(y)); return; }
  el.setAttribute('points', shape.polygon.map(([lx, ly]) =>
    px(x + c * lx - s * ly) + ',' + py(y + s * lx + c * ly)).join(' '));
}
function make(shape, text) {
  const el = document.createElementNS(NS, shape.circle !== undefined ? 'circle' : 'polygon');
  if (shape.circle !== undefined) el.setAttribute('r', shape.circle * f.scale);
  attrs(el, text);
  return el;
}
const layer = document.createElementNS(NS, 'g'); layer.setAttribute('id', 'moving');
svg.insertBefore(layer, document.getElementById('legend'));
// The robot's trail, a segment a step in its location class's colour, shown up to the time shown.
const trail = path.slice(0, -1).map((s, k) => {
  const el = document.createElementNS(NS, 'line');
  el.setAttribute('x1', px(s.robot[0])); el.setAttribute('y1', py(s.robot[1]));
  el.setAttribute('x2', px(path[k + 1].robot[0])); el.setAttribute('y2', py(path[k + 1].robot[1]));
  el.setAttribute('stroke', style.locations[s.location || 'move'] || style.locations.move);
  el.setAttribute('stroke-width', '2.5'); layer.appendChild(el); return el;
});
// Each object with its mRegions and its name, all moving with it.
const objects = g.movable.map(m => {
  const o = style.objects[m.name];
  const regions = o.regions.map(r => { const el = make({polygon: r.polygon}, r.attrs); layer.appendChild(el); return el; });
  const body = make(m.shape, o.attrs); layer.appendChild(body);
  return {m, o, regions, body};
});
const bodies = g.robot.bodies.map(b => { const el = make(b.shape, style.robot); layer.appendChild(el); return [b, el]; });
// Names last, over everything that moves.
for (const ob of objects) {
  ob.name = document.createElementNS(NS, 'text'); attrs(ob.name, style.label);
  ob.name.setAttribute('fill', '#000'); ob.name.setAttribute('font-size', ob.o.label_size);
  ob.name.textContent = ob.m.name; layer.appendChild(ob.name);
}
const slider = document.getElementById('time'), clock = document.getElementById('clock');
const where = document.getElementById('where'), button = document.getElementById('play');
slider.max = path.length - 1;
function show(i) {
  const s = path[i];
  for (const {m, o, regions, body, name} of objects) {
    const pose = s.objects[m.name] || m.pose;
    place(body, m.shape, pose);
    regions.forEach((el, k) => place(el, {polygon: o.regions[k].polygon}, pose));
    name.setAttribute('x', px(pose[0])); name.setAttribute('y', py(pose[1]) + 4);
  }
  bodies.forEach(([b, el], k) => place(el, b.shape, s.robot_bodies[k]));
  trail.forEach((el, k) => el.setAttribute('visibility', k < i ? 'visible' : 'hidden'));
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
        const double x0 = g["workspace"]["min"][0], y1 = g["workspace"]["max"][1];
        // The still parts (walls, places, goal, legend, scale bar) come from the scene picture;
        // the script draws what moves, in the same styles.
        std::string svg = sceneSvg(in, Layers::StillOnly);
        svg = svg.substr(svg.find("<svg"));
        const json &objects = in.knowledge["objects"];
        const json &kappa = in.knowledge["kappa_at_start"]["objects"];
        const std::vector<std::string> colours = objectColours(movableNames(g));
        json objectStyles = json::object();
        for (std::size_t i = 0; i < objects.size(); ++i)
        {
            json regions = json::array();
            for (std::size_t r = 0; r < objects[i]["regions"].size(); ++r)
                regions.push_back({{"polygon", objects[i]["regions"][r]["polygon"]},
                                   {"attrs", regionAttrs(kappa[i]["regions_active"][r].get<bool>())}});
            const std::string drawn =
                drawnClass(objects[i].value("classification", "free"), kappa[i].value("class_now", "free"));
            objectStyles[objects[i]["name"].get<std::string>()] = {
                {"attrs", "fill=\"" + colours[i] + "\" fill-opacity=\"0.85\" " + classOutline(drawn)},
                {"regions", regions},
                {"label_size", labelSize(g["movable"][i]["shape"], objects[i]["name"], pictureScale(g))}};
        }
        json locations = json::object();
        for (const char *l : {"move", "interaction", "contact", "plain"})
            locations[l] = locationColour(l);
        const json style = {{"objects", objectStyles},
                            {"locations", locations},
                            {"robot", movingRobotAttrs()},
                            {"label", "text-anchor=\"middle\" " + labelHaloAttrs()}};
        // The states carry only the objects that move; the script keeps the others at the
        // scene's pose (a long plan among many objects stays a small page).
        json path = in.solution["path"];
        for (const std::string &name : movableNames(g))
            if (!objectMoves(path, name))
                for (json &s : path)
                    s["objects"].erase(name);
        roundNumbers(path);
        const json data = {{"frame", {{"x0", x0}, {"y1", y1}, {"scale", pictureScale(g)}}},
                           {"geometry", g},
                           {"style", style},
                           {"path", path}};
        const std::string title = g["name"].get<std::string>() + ": " + in.solution.value("mode", "") + "-" +
                                  in.solution.value("planner", "") + ", seed " + std::to_string(in.solution.value("seed", 0));
        std::ostringstream o;
        o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>kpmp: " << escape(title)
          << "</title>\n<style>body{font-family:sans-serif;margin:16px}#controls{margin:8px 0}#time{width:60%}"
             "#where{margin-left:12px;font-weight:bold}"
          << ".contact{color:" << locationColour("contact") << "}.interaction{color:" << locationColour("interaction")
          << "}.move{color:" << locationColour("move") << "}.plain{color:" << locationColour("plain")
          << "}</style></head>\n<body>\n<h2>" << escape(title) << "</h2>\n<div id=\"controls\"><button id=\"play\">Play</button> <input id=\"time\" type=\"range\" "
                      "min=\"0\" value=\"0\"> <span id=\"clock\"></span><span id=\"where\"></span></div>\n<div id=\"view\">"
          << svg << "</div>\n<script id=\"kpmp-data\" type=\"application/json\">" << scriptSafe(data.dump())
          << "</script>\n<script>" << kScript << "</script>\n</body></html>\n";
        return o.str();
    }
}  // namespace cli::render
