#!/usr/bin/env bash
# Issue 14's campaign (docs/reliability.md): runs fuzz targets (scripts/fuzz.sh, niced, merging
# each corpus into fuzz/corpus/) until each has had its CPU-minutes. Beside other work a run
# gets less CPU than its wall time, so a target runs in rounds, each asking for what is left,
# until it is within 30 s of its share. A round that finds something ends the target.
# Usage: [SKIP_BUILD=1] scripts/fuzz_campaign.sh NAME TARGET:MINUTES...
# Writes build-fuzz/ledger.NAME, a line a round: target, round, wall seconds asked, CPU
# seconds got, executions, exit status, clock time; each round's libFuzzer log is kept as
# build-fuzz/findings/TARGET.roundN.log. Two may run at once on different targets, one a core:
# start the second once the first has built. fuzz.sh is copied first, so editing it does not
# change a running campaign.
set -uo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: scripts/fuzz_campaign.sh NAME TARGET:MINUTES...}
shift
mkdir -p build-fuzz
script=build-fuzz/fuzz.$name.sh
cp scripts/fuzz.sh "$script"
built=${SKIP_BUILD:-0}  # SKIP_BUILD=1: use what build-fuzz already has (a second lane beside a first)
for spec in "$@"; do
  target=${spec%%:*}
  owed=$(awk -v m="${spec#*:}" 'BEGIN { printf "%d", m * 60 }')
  got=0 round=0
  while ((got < owed - 30)); do
    round=$((round + 1))
    wall=$((owed - got + 20))
    SKIP_BUILD=$built TIMEOUT=10 MERGE=1 nice -n 19 bash "$script" "$wall" "$target" >> "build-fuzz/campaign.$name.out" 2>&1
    status=$?
    built=1
    cpu=$(awk '{ printf "%d", $1 + $2 }' "build-fuzz/findings/$target.log.cpu" 2> /dev/null || echo 0)
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/findings/$target.log" | grep -o '[0-9]*$')
    cp "build-fuzz/findings/$target.log" "build-fuzz/findings/$target.round$round.log"
    echo "$target $round $wall ${cpu:-0} ${runs:-0} rc=$status $(date +%H:%M)" >> "build-fuzz/ledger.$name"
    got=$((got + ${cpu:-0}))
    ((status == 0 && ${cpu:-0} > 0)) || break
  done
done
echo "done $(date +%H:%M)" >> "build-fuzz/ledger.$name"
