#!/usr/bin/env bash
# Builds the libFuzzer targets with clang under ASan+UBSan and runs each for
# SECONDS (default 60). usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# New inputs go to build-fuzz/corpus/TARGET; a crash leaves its input in
# build-fuzz/artifacts/ and makes the script fail: add it to fuzz/corpus/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scene fuzz_ontology fuzz_capi)
build=${KPMP_FUZZ_BUILD_DIR:-build-fuzz}
CC=clang CXX=clang++ cmake -S . -B "$build" -DKPMP_FUZZ=ON -DKPMP_BUILD_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log"
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
mkdir -p "$build/artifacts"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  seeds=(fuzz/corpus/${t#fuzz_})
  case $t in fuzz_scene|fuzz_ontology) seeds+=(scenes scenes/ontology scenes/place) ;; esac
  mkdir -p "$build/corpus/$t"
  echo "== $t for ${seconds}s"
  "$build/fuzz/$t" -max_total_time="$seconds" -print_final_stats=1 -timeout=20 -rss_limit_mb=4096 \
    -artifact_prefix="$build/artifacts/$t-" "$build/corpus/$t" "${seeds[@]}" 2>&1 | tail -n 12
done
