#!/usr/bin/env bash
# Issue 14 §2: builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-sanitize/, GCC: clang 14 cannot compile LibTorch 1.13's headers) and runs it. Any
# report fails the test that caused it: UBSan stops at its first finding, ASan at any memory
# error, LeakSanitizer at exit.
# Usage: scripts/sanitize.sh [ctest arguments, e.g. -R Mesh]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-sanitize
mkdir -p "$build"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
# The options apply while building too: test discovery runs every instrumented executable.
# allocator_may_return_null: tests that cap memory expect std::bad_alloc, not an ASan abort.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$(command -v g++)" -DCMAKE_CXX_FLAGS="$flags" \
  -DSKINPOSE_BUILD_TESTS=ON -DSKINPOSE_BUILD_BENCHMARKS=OFF -DSKINPOSE_BUILD_PYTHON=OFF > "$build/configure.log"
cmake --build "$build" --parallel "$(nproc)" --target skinpose_tests > "$build/build.log" \
  || { grep -m 20 -E "error|FAILED" "$build/build.log" >&2; exit 1; }
# ResolutionSweep poses meshes of up to 50 000 vertices: under ASan (several times slower) it
# ran 30 minutes without finishing (18 Dec). The plain build runs it.
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -E '^ResolutionSweep[.]' "$@"
