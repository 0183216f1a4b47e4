"""One vocabulary: the field list of docs/metrics.md ("Result fields") against every output that
gives a result: kpmp_metrics in the C header, the JSON of a solution, the bench's runs.csv,
runs.json and OMPL log, Python's Solution and Lua's solution table. Fails naming each field an
output has that the list lacks, and each field the list gives an output that it lacks.

usage: check_result_fields.py SOURCE KPMP_CLI LIBKPMP LUAJIT WORK"""
import ctypes
import json
import pathlib
import re
import shutil
import subprocess
import sys

source, cli, library, luajit, work = (pathlib.Path(a) for a in sys.argv[1:6])
sys.path.insert(0, str(source / "bindings" / "python"))
import os  # noqa: E402

os.environ["KPMP_LIBRARY"] = str(library)
import kpmp  # noqa: E402

# The list: per output letter, the names; and the OMPL log's own names for some fields.
doc = (source / "docs" / "metrics.md").read_text()
section = doc[doc.index("## Result fields"):]
section = section[:section.index("\n## ", 3)]
listed = {letter: set() for letter in "CJVROPL"}
ompl_name = {}
for line in section.splitlines():
    m = re.match(r"\| `([a-z_]+)` \|[^|]*\| ([A-Z ]+) \| (.*) \|$", line)
    if not m:
        continue
    name, where, meaning = m.groups()
    for letter in where.split():
        listed[letter].add(name)
    own = re.search(r"\(O: `([^`]+)`\)", meaning)
    ompl_name[name] = own.group(1) if own else name
if not listed["C"]:
    sys.exit("docs/metrics.md: no Result fields table found")

found = {letter: set() for letter in "CJVROPL"}
# C: kpmp_metrics' fields.
header = (source / "include" / "kpmp" / "kpmp.h").read_text()
struct = header[header.index("typedef struct kpmp_metrics {"):header.index("} kpmp_metrics;")]
found["C"] = {f for f in re.findall(r"^\s+[a-z_]+ ([a-z_]+);", struct, re.M)} - {"struct_size"}

# J: the JSON of solutions (with the path and the tree), of one with objects to place and of a robust plan.
def solution_keys(solution):
    text = ctypes.c_void_p()
    kpmp._native.lib.kpmp_solution_json(solution._handle, 3, ctypes.byref(text))
    keys = set(json.loads(ctypes.cast(text, ctypes.c_char_p).value.decode()))
    kpmp._native.lib.kpmp_string_free(text)
    return keys

scene = kpmp.Scene.load(str(source / "scenes" / "holonomic-push.json"))
plain = kpmp.Planner(scene, planner="kpiece", mode="kappa", seed=1, max_propagations=20000).solve(60.0)
found["J"] |= solution_keys(plain)
plate = kpmp.Scene.load(str(source / "scenes" / "place" / "crate-plate.json"))
found["J"] |= solution_keys(kpmp.Planner(plate, planner="kpiece", seed=1, max_propagations=20000).solve(60.0))
robust = kpmp.Planner(scene, planner="kpiece", seed=1, max_propagations=3000)
robust.set_uncertainty((source / "scenes" / "uncertainty" / "objects-20pc-1cm.json").read_text())
robust.set_param("robust.particles", 2)
found["J"] |= solution_keys(robust.solve(60.0))

# P: Solution's public data attributes.
found["P"] = {k for k in vars(plain) if not k.startswith("_") and k != "scene"}

# V, R, O: a bench run with robustness.
shutil.rmtree(work, ignore_errors=True)
subprocess.run([str(cli), "bench", str(source / "scenes" / "holonomic-push.json"), "--planners", "kpiece",
                "--modes", "kappa", "--runs", "1", "--max-propagations", "20000", "--robustness", "2",
                "--uncertainty", "@" + str(source / "scenes" / "uncertainty" / "objects-20pc-1cm.json"),
                "--out", str(work)], check=True, capture_output=True)
found["V"] = set((work / "runs.csv").read_text().splitlines()[0].split(","))
found["R"] = set(json.loads((work / "runs.json").read_text())["runs"][0])
log = (work / "holonomic-push.log").read_text().splitlines()
at = next(i for i, l in enumerate(log) if l.endswith("properties for each run"))
count = int(log[at].split()[0])
ompl_found = {l.rsplit(" ", 1)[0] for l in log[at + 1:at + 1 + count]}
# The OMPL log names fields by the list's names but where OMPL has its own.
found["O"] = {name for name in ompl_name if ompl_name[name] in ompl_found} | \
             {n for n in ompl_found if n not in ompl_name.values()}

# L: the keys of Lua's solution table.
lua = ("package.path = '%s/bindings/lua/?.lua;' .. package.path\n"
       "local kpmp = require('kpmp')\n"
       "local scene = assert(kpmp.load_scene('%s/scenes/holonomic-push.json'))\n"
       "local plan = assert(kpmp.plan(scene, {planner = 'kpiece', seed = 1, max_propagations = 20000}))\n"
       "for k in pairs(plan) do print(k) end\n") % (source, source)
out = subprocess.run([str(luajit), "-e", lua], check=True, capture_output=True, text=True,
                     env=dict(os.environ, KPMP_LIBRARY=str(library))).stdout
found["L"] = set(out.split())

names = {"C": "kpmp_metrics", "J": "the solution JSON", "V": "runs.csv", "R": "runs.json", "O": "the OMPL log",
         "P": "Python's Solution", "L": "Lua's solution table"}
problems = []
for letter in "CJVROPL":
    for name in sorted(found[letter] - listed[letter]):
        problems.append(f"{names[letter]} has `{name}`, which docs/metrics.md's Result fields does not list for it")
    for name in sorted(listed[letter] - found[letter]):
        problems.append(f"docs/metrics.md's Result fields lists `{name}` for {names[letter]}, which lacks it")
if problems:
    sys.exit("\n".join(problems))
print("every output's fields are the list's:", {letter: len(found[letter]) for letter in "CJVROPL"})
