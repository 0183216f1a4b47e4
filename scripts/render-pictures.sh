#!/usr/bin/env bash
# Regenerates the README's pictures: each bundled scene planned with
# kappa-KPIECE1, seed 1, drawn by `kpmp render` into docs/pictures/.
set -euo pipefail
cd "$(dirname "$0")/.."
kpmp=${KPMP:-build/cli/kpmp}
mkdir -p docs/pictures
for scene in holonomic-push car-push arm-push; do
  "$kpmp" render "scenes/$scene.json" --plan --seed 1 --time-limit 60 --out "docs/pictures/$scene.svg"
done
