#!/usr/bin/env bash
# Planning time of two builds of kpmp side by side: for each scene and seed,
# the base build's run, then the new build's, in turn (the machine's noise
# falls on both alike). Prints per scene the solved counts, the median
# planning times and propagations, and the ratio new / base.
#
#   bench/compare_builds.sh BASE_BUILD NEW_BUILD SCENE... [-- PLAN OPTIONS...]
#
# BASE_BUILD and NEW_BUILD are build directories (each with cli/kpmp and
# capi/libkpmp.so); a source checkout of another commit builds one:
#   git worktree add /tmp/base c332ddd && cmake -S /tmp/base -B /tmp/base/build && \
#     cmake --build /tmp/base/build --target kpmp_cli
# Defaults: --planner kpiece --mode kappa --time-limit 60 --no-shortcut, seeds 1-10 (SEEDS="...").
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,15p' "$0" >&2
  exit 2
fi
base=$(cd "$1" && pwd) new=$(cd "$2" && pwd)
shift 2
scenes=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do scenes+=("$1"); shift; done
[ $# -gt 0 ] && shift
options=("$@")
[ ${#options[@]} -eq 0 ] && options=(--planner kpiece --mode kappa --time-limit 60 --no-shortcut)
rows=$(mktemp)
trap 'rm -f "$rows"' EXIT
for scene in "${scenes[@]}"; do
  for seed in ${SEEDS:-1 2 3 4 5 6 7 8 9 10}; do
    for which in base new; do
      build=$base; [ $which = new ] && build=$new
      LD_LIBRARY_PATH="$build/capi" "$build/cli/kpmp" plan "$scene" "${options[@]}" --seed "$seed" --json \
        2>/dev/null | python3 -c "
import json, sys
d = json.load(sys.stdin)
print('$scene', $seed, '$which', int(d['solved']), d['planning_time_s'], d['propagations'], int(d['replay_ok']))" \
        >> "$rows" || true
    done
  done
done
python3 - "$rows" <<'EOF'
import statistics, sys
rows = [line.split() for line in open(sys.argv[1])]
print("| scene | base solved | new solved | base median s | new median s | new / base | base propagations | new propagations |")
print("|---|---|---|---|---|---|---|---|")
for scene in dict.fromkeys(r[0] for r in rows):
    stats = {}
    for which in ("base", "new"):
        runs = [r for r in rows if r[0] == scene and r[2] == which]
        stats[which] = (sum(int(r[3]) for r in runs), len(runs), statistics.median(float(r[4]) for r in runs),
                        statistics.median(int(r[5]) for r in runs))
    b, n = stats["base"], stats["new"]
    print(f"| {scene} | {b[0]}/{b[1]} | {n[0]}/{n[1]} | {b[2]:.3f} | {n[2]:.3f} | {n[2] / b[2]:.2f} | {b[3]:.0f} | {n[3]:.0f} |")
EOF
