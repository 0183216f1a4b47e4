#!/usr/bin/env bash
# Set-up, build, then plan the bundled holonomic pushing scene with kappa-KPIECE1.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build=${KPMP_BUILD_DIR:-build}
"$build/cli/kpmp" knowledge scenes/holonomic-push.json
"$build/cli/kpmp" plan scenes/holonomic-push.json --planner kpiece --mode kappa --seed 1 --time-limit 30
