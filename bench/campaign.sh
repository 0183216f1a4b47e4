#!/usr/bin/env bash
# The campaign behind bench/README.md's results page: every figure of the page measured in one
# run, on one commit, from a clean build, then the page written from what the run measured
# (bench/results.py). Run it from the repository root on an otherwise idle machine:
#
#     bash bench/campaign.sh [OUT]        # OUT: /tmp/kpmp-campaign by default; about 50 min on 2 cores
#
# Each stage writes its outputs under OUT/<stage>/ and its console under OUT/<stage>.log; a stage
# whose folder holds a file named `done` is skipped, so a campaign cut short goes on where it
# stopped (remove OUT to measure afresh). Nothing else should run meanwhile: every figure is a
# median or a ratio of medians over seeds measured side by side, on a machine of 2 shared cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/kpmp-campaign}
build=build-campaign
mkdir -p "$out"
start=$(date +%s)
say() { echo "campaign: $*" >&2; }

# A clean build of the commit the page will name (uncommitted changes are recorded as such).
if [ ! -f "$out/build.done" ]; then
  say "clean build in $build/"
  rm -rf "$build"
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$out/build.log"
  cmake --build "$build" -j 2 >>"$out/build.log"
  { git rev-parse HEAD; git status --porcelain | grep -q . && echo dirty || echo clean; } >"$out/commit"
  touch "$out/build.done"
fi
kpmp="$build/cli/kpmp"

# stage NAME COMMAND...: runs the command once, its console into OUT/NAME.log.
stage() {
  local name=$1
  shift
  if [ -f "$out/$name/done" ]; then
    say "$name: done before, kept"
    return
  fi
  say "$name: $*"
  rm -rf "${out:?}/$name"
  mkdir -p "$out/$name"
  local t0
  t0=$(date +%s)
  "$@" >"$out/$name.log" 2>&1 || {
    local rc=$?
    # kpmp bench exits 1 when some run did not solve: a figure, not a failure.
    if [ "$rc" -ne 1 ]; then
      say "$name failed ($rc): see $out/$name.log"
      exit "$rc"
    fi
  }
  echo $(($(date +%s) - t0)) >"$out/$name/seconds"
  touch "$out/$name/done"
}

# The generated families the defaults are judged on: 10 scene seeds each (101-110).
families() {
  local dir=$1
  for s in $(seq 101 110); do
    "$kpmp" generate corridor --objects 20 --seed "$s" --name cord-"$s" --out "$dir"
    "$kpmp" generate corridor --objects 20 --seed "$s" --robot car --name corc-"$s" --out "$dir"
    "$kpmp" generate gap --objects 10 --seed "$s" --name gapd-"$s" --out "$dir"
    "$kpmp" generate corridor --objects 20 --seed "$s" --shapes mixed --name mixd-"$s" --out "$dir"
    "$kpmp" generate goal-ring --objects 20 --seed "$s" --robot car --name ringc-"$s" --out "$dir"
    "$kpmp" generate arm-clutter --objects 4 --seed "$s" --name armc-"$s" --out "$dir"
  done >/dev/null
}
bench_families() {
  families "$out/families/scenes"
  "$kpmp" bench "$out"/families/scenes/*.json --out "$out/families" --planners kpiece,rrt \
    --modes kappa,plain,kappa-first --runs 1 --time-limit 20
}

# The paper's three scenes: kappa against both baselines, and kappa-first.
stage paper "$kpmp" bench scenes/holonomic-push.json scenes/car-push.json scenes/arm-push.json \
  --out "$out/paper" --planners kpiece,rrt --modes kappa,plain,plain-narrow,kappa-first --runs 10 --time-limit 20
# The paper's rules exactly (reasoning.rule paper), beside the default's.
paper_rules() {
  mkdir -p "$out/paper-rules/scenes"
  for s in holonomic-push car-push arm-push; do
    python3 - "$s" "$out/paper-rules/scenes" <<'EOF'
import json, os, sys
name, dest = sys.argv[1], sys.argv[2]
scene = json.load(open(f"scenes/{name}.json"))
scene.setdefault("reasoning", {})["rule"] = "paper"
scene["ontology"] = os.path.relpath(os.path.abspath(f"scenes/{scene['ontology']}"), dest)
json.dump(scene, open(os.path.join(dest, f"{name}.json"), "w"), indent=2)
EOF
  done
  "$kpmp" bench "$out"/paper-rules/scenes/*.json --out "$out/paper-rules" --planners kpiece,rrt \
    --modes kappa,plain --runs 10 --time-limit 20
}
stage paper-rules paper_rules
stage corridor "$kpmp" bench scenes/clutter/corridor-40.json --out "$out/corridor" --planners kpiece,rrt \
  --modes kappa,plain,kappa-first --runs 10 --time-limit 20
stage families bench_families
stage place "$kpmp" bench scenes/place/crate-plate.json scenes/place/box-mark.json scenes/place/cart-bay.json \
  --out "$out/place" --planners kpiece --modes kappa,plain --runs 10 --time-limit 60
stage scaling python3 bench/clutter_scaling.py --new "$build" --out "$out/scaling/scenes"
live_world() {
  local gen="$out/live/scenes"
  mkdir -p "$gen"
  "$kpmp" generate corridor --objects 20 --seed 101 --name cor-disc-101 --out "$gen" >/dev/null
  "$kpmp" generate corridor --objects 20 --seed 101 --robot car --name cor-car-101 --out "$gen" >/dev/null
  "$kpmp" generate goal-ring --objects 20 --seed 101 --name ring-disc-101 --out "$gen" >/dev/null
  "$kpmp" generate relocate --objects 10 --seed 7 --name relocate-10-7 --out "$gen" >/dev/null
  "$build/bench/live_world_bench" --seeds 10 scenes/holonomic-push.json scenes/car-push.json \
    scenes/arm-push.json "$gen"/cor-disc-101.json "$gen"/cor-car-101.json "$gen"/ring-disc-101.json \
    "$gen"/relocate-10-7.json
}
stage live live_world
stage robust "$build/bench/robustness_bench" --uncertainty scenes/uncertainty/objects-20pc-1cm.json --seeds 10 \
  --time-limit 60 --worlds 200 --particles 16 --share 1.0 scenes/holonomic-push.json scenes/car-push.json

echo $(($(date +%s) - start)) >"$out/seconds"
say "measured in $(($(date +%s) - start)) s; writing bench/README.md's results page"
python3 bench/results.py "$out" bench/README.md
