#!/usr/bin/env bash
# Set-up, build, then run the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build=${KPMP_BUILD_DIR:-build}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
