"""kpmp render, every bundled scene: the legend names exactly the kinds of marks drawn, each
object has its own colour and its name on it, a place has its object's colour, the path's
pushing colour is not the walls' red, and the scale bar is a round length at the picture's
scale. The animation page draws no start copies: its still picture leaves the objects and the
robot to the script, which moves each object's mRegions with it (run, where Node is
installed, by check_animation.js).

usage: check_pictures.py KPMP SOURCE WORK
"""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

KPMP, SOURCE, WORK = sys.argv[1:4]
NODE = shutil.which("node") or shutil.which("nodejs")
FIXED_RED = "#d62728"
# A search budget that keeps the test short; a plan cut short is drawn all the same (exit 1).
BUDGET = ["--time-limit", "10", "--max-propagations", "3000"]


def bundled_scenes():
    for folder, _, files in sorted(os.walk(os.path.join(SOURCE, "scenes"))):
        for f in sorted(files):
            if f.endswith(".json"):
                path = os.path.join(folder, f)
                with open(path) as h:
                    if "robot" in json.load(h):
                        yield path


def render(scene, out, *extra):
    r = subprocess.run([KPMP, "render", scene, "--out", out, *extra], capture_output=True, text=True)
    assert r.returncode in (0, 1), "kpmp render %s failed (%d): %s" % (scene, r.returncode, r.stderr)
    return r


def check_svg(svg_path, scene):
    root = ET.parse(svg_path).getroot()
    where = os.path.basename(svg_path)
    marks = {e.get("data-mark") for e in root.iter() if e.get("data-mark")}
    legend = {e.get("data-legend") for e in root.iter() if e.get("data-legend")}
    assert marks, "%s: no marks drawn" % where
    assert marks == legend, "%s: marks without a legend entry %s, entries without a mark %s" % (
        where, sorted(marks - legend), sorted(legend - marks))
    texts = ["".join(e.itertext()) for e in root.iter() if e.get("data-legend")]
    assert not [t for t in texts if t.startswith("? ")], "%s: legend entries of unknown kinds: %s" % (where, texts)

    movable = [m["name"] for m in scene.get("movable", [])]
    fills = {}
    for e in root.iter():
        ident = e.get("id") or ""
        if ident.startswith("object-"):
            shape = [c for c in e if c.tag.endswith(("polygon", "circle"))][0]
            fills[ident[len("object-"):]] = shape.get("fill")
    assert sorted(fills) == sorted(movable), "%s: object groups %s, scene %s" % (where, sorted(fills), movable)
    assert len(set(fills.values())) == len(fills), "%s: two objects share a colour: %s" % (where, fills)
    labels = {"".join(e.itertext()) for e in root.iter() if e.get("class") == "label"}
    assert set(movable) <= labels, "%s: objects without their name on them: %s" % (where, set(movable) - labels)

    for e in root.iter():
        if e.get("class") == "place":
            name = "".join(e.find("{http://www.w3.org/2000/svg}title").itertext())[len("place of "):]
            circle = e.find("{http://www.w3.org/2000/svg}circle")
            assert circle.get("stroke") == fills[name], "%s: the place of %s is not in its colour" % (where, name)

    for e in root.iter():
        if (e.get("data-mark") or "").startswith("path-"):
            assert e.get("stroke") != FIXED_RED, "%s: a path segment in the walls' red" % where
    pushing = [e for e in root.iter() if e.get("data-mark") == "path-contact"]
    if pushing:
        assert pushing[0].get("stroke") not in fills.values(), "%s: pushing drawn in an object's colour" % where

    bar = root.find(".//{http://www.w3.org/2000/svg}g[@id='scale-bar']")
    assert bar is not None, "%s: no scale bar" % where
    length = float(bar.get("data-length"))
    mantissa = length / 10 ** math.floor(math.log10(length) + 1e-9)
    assert any(abs(mantissa - m) < 1e-6 for m in (1, 2, 5)), "%s: scale bar of %g m" % (where, length)
    line = bar.find("{http://www.w3.org/2000/svg}line")
    px = float(line.get("x2")) - float(line.get("x1"))
    workspace = root.find(".//{http://www.w3.org/2000/svg}rect[@id='workspace']")
    per_metre = float(workspace.get("width")) / float(workspace.get("data-width-m"))
    assert abs(px - length * per_metre) < 0.05, "%s: a %g m bar is %.2f px at %.2f px/m" % (where, length, px, per_metre)
    return marks


def check_animation(html_path, scene):
    page = open(html_path).read()
    where = os.path.basename(html_path)
    svg = page[page.index("<svg"):page.index("</svg>") + 6]
    root = ET.fromstring(svg)
    drawn = {e.get("id") for e in root.iter() if e.get("id")}
    copies = sorted(i for i in drawn if i.startswith(("object-", "region-", "robot-")))
    assert not copies, "%s: the still picture holds copies of what moves: %s" % (where, copies)
    legend = {e.get("data-legend") for e in root.iter() if e.get("data-legend")}
    assert "robot" in legend and any(k.startswith("path-") for k in legend), "%s: legend %s" % (where, legend)
    data = json.loads(re.search(r'<script id="kpmp-data" type="application/json">(.*?)</script>', page, re.S)
                      .group(1).replace("<\\/", "</"))
    for m in scene.get("movable", []):
        style = data["style"]["objects"][m["name"]]
        assert "fill=" in style["attrs"], "%s: no colour for %s" % (where, m["name"])
        assert "regions" in style, "%s: %s's mRegions do not move with it" % (where, m["name"])
    colours = data["style"]["locations"]
    assert len(set(colours.values())) == len(colours) and FIXED_RED not in colours.values(), colours
    if NODE:  # the page's script, run against a stand-in DOM
        r = subprocess.run([NODE, os.path.join(SOURCE, "tests", "check_animation.js"), html_path],
                           capture_output=True, text=True)
        assert r.returncode == 0, "%s: %s%s" % (where, r.stdout, r.stderr)


os.makedirs(WORK, exist_ok=True)
seen = set()
count = 0
for scene_path in bundled_scenes():
    with open(scene_path) as h:
        scene = json.load(h)
    stem = os.path.join(WORK, os.path.relpath(scene_path, os.path.join(SOURCE, "scenes")).replace("/", "-")[:-5])
    render(scene_path, stem + "-scene.svg")
    seen |= check_svg(stem + "-scene.svg", scene)
    render(scene_path, stem + "-plan.svg", "--plan", "--seed", "1", *BUDGET, "--animate", stem + "-plan.html")
    seen |= check_svg(stem + "-plan.svg", scene)
    check_animation(stem + "-plan.html", scene)
    count += 1
# Plain mode's path has a colour of its own, and the tree is a mark of its own.
holonomic = os.path.join(SOURCE, "scenes", "holonomic-push.json")
render(holonomic, os.path.join(WORK, "plain.svg"), "--plan", "--mode", "plain", "--seed", "1", "--tree", *BUDGET)
with open(holonomic) as h:
    seen |= check_svg(os.path.join(WORK, "plain.svg"), json.load(h))
for kind in ("fixed", "region-active", "region-off", "object-free", "object-constrained", "goal", "place",
             "robot-start", "robot-end", "object-trajectory", "path-move", "path-contact", "path-plain", "tree"):
    assert kind in seen, "no bundled picture draws %s: the test does not cover it" % kind
print("pictures ok: %d scenes, marks %s" % (count, sorted(seen)))
