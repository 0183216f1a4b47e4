"""Two shards of a campaign, merged, equal the campaign run whole: the same rows
in the same order (timings aside: the runs end by a work budget, so every other
field is the same on any machine)."""
import csv
import pathlib
import shutil
import subprocess
import sys

kpmp, source, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
shutil.rmtree(work, ignore_errors=True)
campaign = [kpmp, "bench", str(source / "scenes/holonomic-push.json"), "--planners", "kpiece,rrt", "--runs", "2",
            "--max-propagations", "300", "--time-limit", "600", "--threads", "2"]


def run(args):
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {done.returncode}\n{done.stdout}\n{done.stderr}")


def rows(folder):
    with open(folder / "runs.csv") as f:
        table = list(csv.DictReader(f))
    for r in table:
        for timing in ("planning_time_s", "shortcut_time_s"):
            r.pop(timing)
    return table


run(campaign + ["--out", str(work / "whole")])
run(campaign + ["--shard", "1/2", "--out", str(work / "s1")])
run(campaign + ["--shard", "2/2", "--out", str(work / "s2")])
run([kpmp, "bench", "--merge", str(work / "s1"), str(work / "s2"), "--out", str(work / "merged")])
whole, merged, first = rows(work / "whole"), rows(work / "merged"), rows(work / "s1")
if len(whole) != 12 or len(first) != 6:
    sys.exit(f"expected 12 runs, 6 per shard: {len(whole)}, {len(first)}")
if whole != merged:
    sys.exit("merged shards differ from the whole campaign:\n" + "\n".join(map(str, whole)) + "\n--\n" +
             "\n".join(map(str, merged)))
for f in ("summary.md", "holonomic-push.log", "holonomic-push-power.svg"):
    if not (work / "merged" / f).exists():
        sys.exit(f"--merge did not write {f}")
# A shard shortcut differently is another campaign: --merge refuses it, naming why.
run(campaign + ["--shard", "2/2", "--no-shortcut", "--out", str(work / "s2-raw")])
raw = rows(work / "s2-raw")
if any(r["shortcut_edits"] not in ("0", "0.0") for r in raw) or any(
        r["path_steps"] != r["path_steps_before"] for r in raw):
    sys.exit("--no-shortcut runs were shortcut:\n" + "\n".join(map(str, raw)))
refused = subprocess.run([kpmp, "bench", "--merge", str(work / "s1"), str(work / "s2-raw"), "--out",
                          str(work / "mixed")], capture_output=True, text=True)
if refused.returncode == 0 or "shortcutting differ" not in refused.stderr:
    sys.exit(f"merging shards shortcut differently: exit {refused.returncode}\n{refused.stderr}")
print("2 shards merged equal the whole campaign (12 runs); a shard without shortcutting is refused")
