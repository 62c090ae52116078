#!/usr/bin/env bash
# Issue 14 §1: builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan in build-fuzz/,
# seeds each target's corpus (fuzz/corpus/TARGET, committed, plus fuzz_make_corpus's seeds),
# and runs every target for SECONDS. A crash, a sanitizer report, a leak, an input slower
# than 1 s or over 2 GB fails the script; libFuzzer writes the input as
# build-fuzz/findings/TARGET/crash-* (or leak-, timeout-, oom-). A finding inside a reader's
# child process (util/isolated_call.h) leaves the fuzzer running but writes such a file, so
# any file there fails the target too.
# Usage: [TIMEOUT=S] scripts/fuzz.sh [SECONDS per target, default 20] [TARGET...]
# TIMEOUT (default 1 s) is wall time per input: a campaign niced beside other work waits for
# the cores, so it runs with a longer one and reads the slowest input from the final stats.
# CI runs `scripts/fuzz.sh 5` (the smoke); a campaign runs it niced with a long time, and a
# slow-unit report that replays fast alone is set aside as the cores' wait (set_aside_starved).
# MERGE=1 then minimises what each target's corpus covers into fuzz/corpus/TARGET (committed).
# A campaign may run two instances at once on different targets (one a core), the second
# started once the first has built: each has its own seeds, and a target's files are its own.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
targets=("$@")
((${#targets[@]} > 0)) || targets=(obj ply off glb gltf assimp npz bvh morph_target mhskel mhw model_file rig_json pair_manifest pmd psa)
mkdir -p build-fuzz
# SKIP_BUILD=1 (scripts/fuzz_campaign.sh after its first round) runs what is built.
if [[ ${SKIP_BUILD:-0} != 1 ]]; then
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" \
    -DSKINPOSE_BUILD_FUZZERS=ON -DSKINPOSE_BUILD_TESTS=OFF -DSKINPOSE_BUILD_BENCHMARKS=OFF -DSKINPOSE_BUILD_PYTHON=OFF > build-fuzz/configure.log
  cmake --build build-fuzz --parallel "$(nproc)" --target fuzz_make_corpus "${targets[@]/#/fuzz_}" > build-fuzz/build.log
fi
seeds=build-fuzz/seeds.$$
trap 'rm -rf "$seeds"' EXIT
build-fuzz/fuzz/fuzz_make_corpus "$seeds"
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1
failed=()
# final_stat NAME LOG: a number from libFuzzer's -print_final_stats lines.
final_stat() { grep -o "stat::$1: *[0-9]*" "$2" | grep -o '[0-9]*$'; }
# set_aside_starved TARGET FINDINGS: a "slow-unit" report (an input over 10 s, which does not
# stop the run) or a time-out (over TIMEOUT, which stops it) that replays alone in under a
# second was the niced fuzzer waiting for the cores, not a slow input: it moves to
# build-fuzz/starved/TARGET with a line saying so. Prints "stopped" when a time-out was one.
set_aside_starved() {
  local unit milliseconds
  for unit in "$2"/slow-unit-* "$2"/timeout-*; do
    [[ -e $unit ]] || continue
    milliseconds=$(build-fuzz/fuzz/fuzz_"$1" "$unit" 2>&1 | grep -o 'Executed .* in [0-9]* ms' | grep -o '[0-9]* ms$' | grep -o '[0-9]*')
    if [[ -n $milliseconds ]] && ((milliseconds < 1000)); then
      mkdir -p "build-fuzz/starved/$1" && mv "$unit" "build-fuzz/starved/$1/"
      echo "fuzz: $1: $(basename "$unit") was slow beside other work and replays alone in $milliseconds ms: not a finding" >&2
      [[ $(basename "$unit") != timeout-* ]] || echo stopped
    fi
  done
  return 0
}
for target in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$target findings=build-fuzz/findings/$target
  rm -rf "$corpus"  # every run starts from the same seeds
  rm -rf "$findings"  # a finding is a file written by this run
  mkdir -p "$corpus" "$findings" "fuzz/corpus/$target"
  cp -n fuzz/corpus/"$target"/* "$seeds/$target"/* "$corpus"/ 2> /dev/null || true
  log=build-fuzz/findings/$target.log
  # A fixed seed makes the run a fixed sequence of inputs: a shorter run (CI's) is a prefix
  # of a longer one, so a clean long run here means a clean smoke there.
  # The CPU time it got (user + system, the fuzzer and its children): beside other work, a
  # niced campaign gets less than its wall time.
  status=0
  { TIMEFORMAT='%3U %3S'; time build-fuzz/fuzz/fuzz_"$target" "$corpus" -seed=1 -max_total_time="$seconds" -timeout="${TIMEOUT:-1}" \
      -rss_limit_mb=2048 -malloc_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1 > "$log" 2>&1; } 2> "$log.cpu" || status=$?
  starved=$(set_aside_starved "$target" "$findings")
  # Clean: no finding left, and the fuzzer ran to its time or stopped only for a starved time-out.
  if [[ -z $(ls -A "$findings") ]] && { ((status == 0)) || [[ $starved == *stopped* ]]; }; then
    [[ -z $starved ]] || echo "fuzz: $target: stopped early by a time-out that was the cores' wait; run it again for the rest of its time"
    echo "fuzz: $target: $(final_stat number_of_executed_units "$log") runs in $(awk '{printf "%.0f", $1 + $2}' "$log.cpu") CPU-seconds, no finding," \
      "slowest input $(final_stat slowest_unit_time_sec "$log") s, $(ls "$corpus" | wc -l) inputs in the corpus"
    if [[ ${MERGE:-0} == 1 ]]; then
      rm -rf "fuzz/corpus/$target.new" && mkdir -p "fuzz/corpus/$target.new"
      build-fuzz/fuzz/fuzz_"$target" -merge=1 "fuzz/corpus/$target.new" "$corpus" > "$log.merge" 2>&1
      # Regression inputs (a finding, kept once fixed) stay whether or not they add coverage.
      cp -n "fuzz/corpus/$target"/regression-* "fuzz/corpus/$target.new"/ 2> /dev/null || true
      rm -rf "fuzz/corpus/$target" && mv "fuzz/corpus/$target.new" "fuzz/corpus/$target"
    fi
  else
    echo "fuzz: $target: FINDING, see $log and $findings/" >&2
    failed+=("$target")
  fi
done
((${#failed[@]} == 0)) || { echo "fuzz: findings in ${failed[*]}" >&2; exit 1; }
