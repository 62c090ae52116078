#!/usr/bin/env bash
# The test suite, README's second command: ctest on build/ (two at a time, each failure's output
# shown), then one line on the tests that skipped for want of the data folder beside the
# repository (MakeHuman's assets, the motion-capture clips: ../shared/data, or
# $SKINPOSE_MAKEHUMAN and $SKINPOSE_MOCAP). Extra arguments go to ctest (-R NAME, say).
# Exits with ctest's status.
set -uo pipefail
cd "$(dirname "$0")/.."
summary=$(mktemp)
trap 'rm -f "$summary"' EXIT
ctest --test-dir build --output-on-failure -j2 "$@" | tee "$summary"
status=${PIPESTATUS[0]}
log=build/Testing/Temporary/LastTest.log
# ctest lists the skipped tests at its end; a test's block in its log (from its "N/M Test:
# NAME" line to the next) says whether it wanted the data.
skipped=$(sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (Skipped)$/\1/p' "$summary")
data=0 other=0
for name in $skipped; do
  if [[ -f $log ]] && awk -v name="$name" '
      /^[0-9]+\/[0-9]+ Test: / { inside = ($3 == name); next }
      inside && /MakeHuman data not found|motion capture not found/ { found = 1 }
      END { exit !found }' "$log"; then
    data=$((data + 1))
  else
    other=$((other + 1))
  fi
done
if (( data > 0 )); then
  echo "tests: $data skipped for want of MakeHuman's data or the motion-capture clips (not found at ../shared/data or \$SKINPOSE_MAKEHUMAN): the generator's and training's tests; bash scripts/get_makehuman.sh fetches MakeHuman's"
else
  echo "tests: none skipped for want of data"
fi
(( other == 0 )) || echo "tests: $other more skipped for want of a package (their lines above say which)"
exit "$status"
