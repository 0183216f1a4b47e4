// kpmp render --animate: the page's script runs against a small stand-in for the DOM (where
// Node is installed and no browser is), and at the last step every object, each of its
// mRegions and its name stand where the plan's last state puts it, the trail is whole, and
// nothing is drawn twice.
// usage: node check_animation.js PAGE.html [--expect-push]  (the plan moves an object)
'use strict';
const fs = require('fs');
const page = fs.readFileSync(process.argv[2], 'utf8');
const data = page.match(/<script id="kpmp-data" type="application\/json">([\s\S]*?)<\/script>/)[1];
const script = page.match(/<script>([\s\S]*?)<\/script>/)[1];

class Element {
  constructor(tag) { this.tag = tag; this.attributes = {}; this.children = []; this.listeners = {}; this.dataset = {}; this.textContent = ''; }
  setAttribute(k, v) { this.attributes[k] = String(v); }
  getAttribute(k) { return this.attributes[k]; }
  appendChild(c) { this.children.push(c); return c; }
  insertBefore(c, ref) { const i = this.children.indexOf(ref); this.children.splice(i < 0 ? this.children.length : i, 0, c); return c; }
  addEventListener(type, f) { this.listeners[type] = f; }
  set value(v) { this._value = String(v); }
  get value() { return this._value || '0'; }
}
const byId = { 'kpmp-data': Object.assign(new Element('script'), { textContent: data }) };
for (const id of ['time', 'clock', 'where', 'play', 'legend']) byId[id] = new Element(id);
const svg = new Element('svg');
svg.children.push(byId.legend);
const document = {
  getElementById: id => byId[id] || null,
  querySelector: () => svg,
  createElementNS: (ns, tag) => new Element(tag),
  body: new Element('body'),
};
new Function('document', 'requestAnimationFrame', 'performance', script)(document, () => {}, { now: () => 0 });
if (document.body.dataset.ready !== 'yes') throw new Error('the script did not finish');

const parsed = JSON.parse(data.replace(/<\\\//g, '</'));
const path = parsed.path, last = path.length - 1;
const shapesNow = () => svg.children.find(c => c.attributes.id === 'moving').children
  .filter(c => c.tag === 'polygon').map(c => c.attributes.points);
const atStart = shapesNow();
byId.time.value = last;
byId.time.listeners.input();
const layer = svg.children.find(c => c.attributes.id === 'moving');
if (!layer || svg.children.indexOf(layer) > svg.children.indexOf(byId.legend)) throw new Error('no moving layer under the legend');
const lines = layer.children.filter(c => c.tag === 'line');
const shown = lines.filter(l => l.attributes.visibility === 'visible').length;
if (lines.length !== last || shown !== last) throw new Error(`trail: ${shown} of ${lines.length} segments shown, ${last} steps`);
const f = parsed.frame, px = x => (x - f.x0) * f.scale, py = y => (f.y1 - y) * f.scale;
const names = layer.children.filter(c => c.tag === 'text');
if (names.length !== parsed.geometry.movable.length) throw new Error(`${names.length} names for ${parsed.geometry.movable.length} objects`);
for (const m of parsed.geometry.movable) {
  const [x, y] = path[last].objects[m.name] || m.pose;
  const name = names.find(n => n.textContent === m.name);
  if (Math.abs(+name.attributes.x - px(x)) > 1e-6 || Math.abs(+name.attributes.y - (py(y) + 4)) > 1e-6)
    throw new Error(`${m.name}'s name is not where the object ended`);
}
// Each object's mRegions are drawn just before it: when it moved, they moved.
const atEnd = shapesNow();
let k = 0, movedRegions = 0;
for (const m of parsed.geometry.movable) {
  const [a, b] = [path[0].objects[m.name] || m.pose, path[last].objects[m.name] || m.pose];
  const moved = Math.hypot(a[0] - b[0], a[1] - b[1]) > 1e-3;
  for (let r = 0; r < parsed.style.objects[m.name].regions.length; ++r, ++k)
    if (moved) {
      if (atStart[k] === atEnd[k]) throw new Error(`${m.name} moved, its mRegion ${r} did not`);
      ++movedRegions;
    }
  if (m.shape.polygon) ++k;
}
const regionCount = Object.values(parsed.style.objects).reduce((n, o) => n + o.regions.length, 0);
const polygons = layer.children.filter(c => c.tag === 'polygon' || c.tag === 'circle');
const bodies = parsed.geometry.robot.bodies.length;
if (polygons.length !== regionCount + parsed.geometry.movable.length + bodies)
  throw new Error(`${polygons.length} shapes drawn for ${regionCount} regions, the objects and ${bodies} robot bodies`);
if (process.argv.includes('--expect-push') && movedRegions === 0) throw new Error('no object moved: the plan shows nothing of the regions');
console.log(`animation ok: ${last} steps, ${parsed.geometry.movable.length} objects, ${regionCount} regions, ${movedRegions} moved`);
