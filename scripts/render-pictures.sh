#!/usr/bin/env bash
# Regenerates docs/pictures: the three paper scenes, a sort scene (`kpmp generate sort`,
# seed 1) and the bundled 40-box corridor, each planned with kappa-KPIECE1, seed 1, drawn by
# `kpmp render` (SVG and PNG), and `kpmp bench`'s charts of the same five
# scenes (kappa and plain, KPIECE1 and RRT, RUNS seeds each, 20 s) in docs/pictures/charts.
# About 6 minutes on 2 cores. usage: bash scripts/render-pictures.sh [--no-charts]
# (KPMP: the kpmp to use, default build/cli/kpmp; RUNS: seeds per chart, default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
kpmp=${KPMP:-build/cli/kpmp}
runs=${RUNS:-5}
charts=yes
[ "${1:-}" = "--no-charts" ] && charts=no
[ -x "$kpmp" ] || { echo "render-pictures: no $kpmp (build first: bash scripts/build.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$kpmp" generate sort --seed 1 --out "$work/sort" >/dev/null
scenes=(scenes/holonomic-push.json scenes/car-push.json scenes/arm-push.json "$work/sort/sort-3.json"
        scenes/clutter/corridor-40.json)
mkdir -p docs/pictures
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .json)
  echo "render-pictures: $name" >&2
  # exit 1 (the plan does not reach the goal) still draws the picture; say so and go on
  "$kpmp" render "$scene" --plan --seed 1 --time-limit 60 --out "docs/pictures/$name.svg" || [ $? -eq 1 ]
done

if [ "$charts" = yes ]; then
  echo "render-pictures: kpmp bench, ${#scenes[@]} scenes x kappa, plain x kpiece, rrt x $runs seeds" >&2
  "$kpmp" bench "${scenes[@]}" --out "$work/bench" --planners kpiece,rrt --modes kappa,plain \
    --runs "$runs" --time-limit 20 || [ $? -eq 1 ]
  mkdir -p docs/pictures/charts
  rm -f docs/pictures/charts/*.svg docs/pictures/charts/*.png
  cp "$work"/bench/*.svg "$work"/bench/*.png docs/pictures/charts/
  cp "$work/bench/summary.md" docs/pictures/charts/summary.md
fi
echo "render-pictures: wrote docs/pictures" >&2
