#!/usr/bin/env bash
# Builds and tests under sanitizers. usage: scripts/sanitize.sh address|thread
#   address: ASan + UBSan (and LeakSanitizer), the whole test suite
#   thread:  ThreadSanitizer, the concurrency test, the sliced queries (a worker thread each) and
#            robustness (worlds on two threads, robust planning's helper thread, the shortcut's
#            judge of a robust plan)
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-address}
bash scripts/install-deps.sh
case $kind in
  address) build=build-asan; flags="address,undefined"; tests=() ;;
  thread)  build=build-tsan; flags="thread"; tests=(-R "test_concurrency|test_live_world|test_robustness|test_uncertainty") ;;
  *) echo "usage: $0 address|thread" >&2; exit 2 ;;
esac
cmake -S . -B "$build" -DKPMP_SANITIZE="$flags" -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build.configure.log"
cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS="halt_on_error=1:suppressions=$PWD/tests/tsan.supp"
# Left out: the bindings and the result-field check (they would load an instrumented library
# into an uninstrumented interpreter) and the install check (its example is not instrumented).
ctest --test-dir "$build" --output-on-failure -E "python_|lua_|love_|result_fields|install_and_use|example_cpp" \
  "${tests[@]}"
