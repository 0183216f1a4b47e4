#!/usr/bin/env bash
# Every generated family (bench/generated_families.sh), 10 scene seeds each (101-110), the default
# mode against plain, KPIECE1 and RRT, side by side in one `kpmp bench` run; then the table of the
# bar each family is judged by (bench/family_bar.py). Run it from the repository root on an
# otherwise idle machine, after `bash scripts/build.sh`:
#
#     bash bench/families.sh [OUT] [SECONDS] [THREADS]   # /tmp/kpmp-families, 60 s, 2 campaign runs at a time
#
# With 2 runs at a time on 2 cores, every run shares the machine with one other (kpmp bench hands
# the runs out in the order scene, mode, planner). About 70 min at 60 s: the runs that do not
# solve (most of the sort families') take their whole limit. Cut short, the same command goes on
# where it stopped (kpmp bench --resume).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/kpmp-families}
limit=${2:-60}
threads=${3:-2}
kpmp=build/cli/kpmp
source bench/generated_families.sh

rm -rf "${out:?}/scenes"
mkdir -p "$out/scenes"
for s in $(seq 101 110); do
  for f in $ALL_FAMILIES; do
    generate_family "$kpmp" "$f" "$s" "$out/scenes"
  done
done
# A run cut short goes on where it stopped (the scenes are the same for the same seeds); OUT/commit
# names the commit of each session.
resume=()
if [ -f "$out/runs.journal" ] && [ ! -f "$out/runs.json" ]; then
  resume=(--resume)
else
  rm -f "$out/runs.json" "$out/commit"
fi
{ git rev-parse HEAD; git status --porcelain | grep -q . && echo dirty || echo clean; } >>"$out/commit"
# kpmp bench exits 1 when some run did not solve: a figure, not a failure.
"$kpmp" bench "$out"/scenes/*.json --out "$out" --planners kpiece,rrt --modes kappa,plain --runs 1 \
  --time-limit "$limit" --threads "$threads" ${resume[@]+"${resume[@]}"} || [ $? -eq 1 ]
python3 bench/family_bar.py "$out" --time-limit "$limit"
