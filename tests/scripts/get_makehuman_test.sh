#!/usr/bin/env bash
# scripts/get_makehuman.sh on a local source laid out like MakeHuman's repositories, made
# here from a few files of the data folder (targets gunzipped back to their upstream form):
# a good copy verifies and equals the data folder byte for byte, a file already there is
# kept, and a changed byte or a missing file fails with one line naming it.
# Skips (exit 77) without MakeHuman's data.
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
data=${SKINPOSE_MAKEHUMAN:-$repo/../shared/data/makehuman}
if [[ ! -f $data/mesh/base.obj ]]; then echo "MakeHuman data not found at $data (set SKINPOSE_MAKEHUMAN): skipped"; exit 77; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A few files of each kind and repository: the base mesh, a target (gzipped here), a rig, a
# pose of the assets repository, mpfb2's weights (gzipped here).
grep -E $'^(mesh/base.obj|targets/buttocks/buttocks-volume-incr.target.gz|rigs/default.mhskel|poses/fight01.bvh|rigs/weights.cmu_mb.json.gz)\t' \
  "$repo/scripts/makehuman_files.tsv" > "$work/files.tsv"
[[ $(wc -l < "$work/files.tsv") == 5 ]] || { echo "FAIL: the file list lacks one of the five test files"; exit 1; }
while IFS=$'\t' read -r path repository commit upstream gzip sha; do
  mkdir -p "$(dirname "$work/source/$repository/$upstream")"
  if [[ $gzip == 1 ]]; then gunzip -c "$data/$path" > "$work/source/$repository/$upstream"; else cp "$data/$path" "$work/source/$repository/$upstream"; fi
done < "$work/files.tsv"
get() { SKINPOSE_MAKEHUMAN_SOURCE="$work/source" SKINPOSE_MAKEHUMAN_FILES="$work/files.tsv" bash "$repo/scripts/get_makehuman.sh" "$@"; }

# A good copy: every file equals the data folder's.
output=$(get "$work/out")
echo "$output"
[[ $output == *"5 files fetched"* ]] || { echo "FAIL: expected 5 files fetched"; exit 1; }
while IFS=$'\t' read -r path _; do cmp -s "$data/$path" "$work/out/$path" || { echo "FAIL: $path differs from the data folder's"; exit 1; }; done < "$work/files.tsv"
# Run again: everything is there and checked, nothing fetched.
[[ $(get "$work/out") == *"0 files fetched, 5 already there"* ]] || { echo "FAIL: a second run fetched again"; exit 1; }

# One line, naming the file, and a non-zero exit.
expect_failure() {
  local what=$1 needle=$2 err
  if err=$(get "$work/bad" 2>&1 > /dev/null); then echo "FAIL: $what was accepted"; exit 1; fi
  [[ $(printf '%s\n' "$err" | wc -l) == 1 && $err == *"$needle"* ]] || { echo "FAIL: $what: expected one line with '$needle', got: $err"; exit 1; }
  echo "$what: $err"
}
bvh="$work/source/makehumancommunity/makehuman-assets/base/poses/fight01.bvh"
cp "$bvh" "$work/fight01.bvh"
printf 'X' | dd of="$bvh" bs=1 seek=100 conv=notrunc status=none
expect_failure "a changed byte" "poses/fight01.bvh: checksum mismatch"
[[ ! -e $work/bad/poses/fight01.bvh ]] || { echo "FAIL: the bad file was kept"; exit 1; }
rm "$bvh"
expect_failure "a missing file" "poses/fight01.bvh: missing"
echo "get_makehuman: 3 checks passed"
