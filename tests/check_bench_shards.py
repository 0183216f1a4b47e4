"""Two shards of a campaign, merged, equal the campaign run whole, and so does a
campaign cut short and resumed from its journal: the same rows in the same order (timings aside: the runs end by a work budget, so every other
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
    """A campaign that ran: exit 0 when every run solved, 1 when some did not (the work budget)."""
    done = subprocess.run(args, capture_output=True, text=True)
    if done.returncode not in (0, 1) or (done.returncode == 1 and "runs did not solve" not in done.stderr):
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
# A merge that lacks a shard fails, naming it, and writes nothing.
lacking = subprocess.run([kpmp, "bench", "--merge", str(work / "s1"), "--out", str(work / "half")],
                         capture_output=True, text=True)
if lacking.returncode != 2 or "missing shard 2/2" not in lacking.stderr or (work / "half" / "runs.csv").exists():
    sys.exit(f"merging one shard of two: exit {lacking.returncode}\n{lacking.stderr}")
nosuch = subprocess.run([kpmp, "bench", "--merge", str(work / "nosuch"), "--out", str(work / "none")],
                        capture_output=True, text=True)
if nosuch.returncode != 2 or "cannot open" not in nosuch.stderr:
    sys.exit(f"merging a folder that does not exist: exit {nosuch.returncode}\n{nosuch.stderr}")
# A campaign cut short (its journal holding 5 runs and half a line) goes on with --resume: it runs
# the other 7 alone, and its rows equal the campaign run whole.
journal = (work / "whole" / "runs.journal").read_text().splitlines()
if len(journal) != 13:
    sys.exit(f"the whole campaign's journal holds {len(journal) - 1} runs, not 12")
cut = work / "cut"
cut.mkdir(parents=True, exist_ok=True)
(cut / "runs.journal").write_text("\n".join(journal[:6]) + "\n" + journal[6][: len(journal[6]) // 2])
resumed = subprocess.run(campaign + ["--resume", "--out", str(cut)], capture_output=True, text=True)
if resumed.returncode not in (0, 1) or "5 of 12 runs in the journal, 7 to run" not in resumed.stderr:
    sys.exit(f"resuming a campaign cut short: exit {resumed.returncode}\n{resumed.stderr}")
if rows(cut) != whole:
    sys.exit("the resumed campaign differs from the whole one:\n" + "\n".join(map(str, rows(cut))))
again = subprocess.run(campaign + ["--resume", "--out", str(cut)], capture_output=True, text=True)
if again.returncode not in (0, 1) or "12 of 12 runs in the journal, 0 to run" not in again.stderr or rows(cut) != whole:
    sys.exit(f"resuming a finished campaign: exit {again.returncode}\n{again.stderr}")
# A journal of other settings is refused, naming them; a folder with none too.
other = subprocess.run(campaign + ["--no-shortcut", "--resume", "--out", str(cut)], capture_output=True, text=True)
if other.returncode != 2 or "a journal of another campaign (shortcutting differ)" not in other.stderr:
    sys.exit(f"resuming with other settings: exit {other.returncode}\n{other.stderr}")
raced = subprocess.run(campaign + ["--search-threads", "2", "--resume", "--out", str(cut)], capture_output=True,
                       text=True)
if raced.returncode != 2 or "(search threads differ)" not in raced.stderr:
    sys.exit(f"resuming with other search threads: exit {raced.returncode}\n{raced.stderr}")
empty = subprocess.run(campaign + ["--resume", "--out", str(work / "fresh")], capture_output=True, text=True)
if empty.returncode != 2 or "cannot open" not in empty.stderr:
    sys.exit(f"resuming where no campaign ran: exit {empty.returncode}\n{empty.stderr}")
# Two scenes of one name would overwrite each other's logs: refused, naming both files.
twin = work / "twin"
twin.mkdir(parents=True, exist_ok=True)
for name in ("a", "b"):
    shutil.copy(source / "scenes/holonomic-push.json", twin / f"{name}.json")
    shutil.copy(source / "scenes/holonomic-push.ttl", twin / "holonomic-push.ttl")
shutil.copytree(source / "scenes/ontology", twin / "ontology", dirs_exist_ok=True)
same = subprocess.run([kpmp, "bench", str(twin / "a.json"), str(twin / "b.json"), "--runs", "1", "--out",
                       str(work / "same")], capture_output=True, text=True)
if same.returncode != 2 or 'two scenes are named "holonomic-push"' not in same.stderr or "b.json" not in same.stderr:
    sys.exit(f"two scenes of one name: exit {same.returncode}\n{same.stderr}")
print("2 shards merged equal the whole campaign (12 runs), and so does a campaign cut short and resumed; a "
      "shard without shortcutting, a journal of other settings, a merge lacking a shard and two scenes of one "
      "name are refused")
