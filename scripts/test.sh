#!/usr/bin/env bash
# The test suite, README's second command: ctest on build/ (two at a time, each failure's output
# shown), then one line on the tests that skipped for want of the data folder beside the
# repository (MakeHuman's assets, the motion-capture clips: ../shared/data, or
# $SKINPOSE_MAKEHUMAN and $SKINPOSE_MOCAP). Extra arguments go to ctest (-R NAME, say).
# Exits with ctest's status.
set -uo pipefail
cd "$(dirname "$0")/.."
ctest --test-dir build --output-on-failure -j2 "$@"
status=$?
log=build/Testing/Temporary/LastTest.log
if [[ -f $log ]]; then
  # A test's block in the log runs from its "N/M Test: NAME" line to the next; it skipped for want
  # of data where it says so and ctest saw the skip.
  read -r data other < <(awk '
    function close_block() { if (skipped) { if (wants_data) data++; else other++ } }
    /^[0-9]+\/[0-9]+ Test: / { close_block(); skipped = 0; wants_data = 0; next }
    /MakeHuman data not found|motion capture not found/ { wants_data = 1 }
    /^Skip (regular expression found|return code)/ { skipped = 1 }
    END { close_block(); print data + 0, other + 0 }' "$log")
  if (( data > 0 )); then
    echo "tests: $data skipped for want of MakeHuman's data or the motion-capture clips (not found at ../shared/data or \$SKINPOSE_MAKEHUMAN): the generator's and training's tests; bash scripts/get_makehuman.sh fetches MakeHuman's"
  else
    echo "tests: none skipped for want of data"
  fi
  (( other == 0 )) || echo "tests: $other more skipped for want of a package (their lines above say which)"
fi
exit "$status"
