#!/usr/bin/env bash
# ctest's entry for the animated GLB in Blender: the CLI poses a bundled body like three
# bundled poses (unrelated poses, so not smoothed over time), once as an animated GLB and once
# as per-frame meshes, and
# tests/blender/test_animated_glb.py opens the GLB in Debian's Blender. Skips (77) without Blender.
# Usage: tests/blender/run_animated_glb_test.sh REPO CLI WORK
set -euo pipefail
repo=$1 cli=$2 work=$3
if ! command -v blender > /dev/null; then
  echo "skipped: blender is not installed (Debian: apt-get install blender)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/poses"
cp "$repo"/examples/bodies/pose_{1,2,3}.ply "$work/poses/"
source=$repo/examples/bodies/body_full.ply
"$cli" --threads 2 transfer --source "$source" --reference-sequence "$work/poses" -o "$work/walk.glb" --fps 10 --smoothing 0 > "$work/transfer.log"
"$cli" --threads 2 transfer --source "$source" --reference-sequence "$work/poses" -o "$work/frames" --format .ply --smoothing 0 > /dev/null
stated=$(sed -n 's/.*plain skinning is \([0-9.]*\) mm per metre.*/\1/p' "$work/transfer.log")
stated_rms=$(sed -n 's/.*at most, \([0-9.]*\) RMS.*/\1/p' "$work/transfer.log")
[[ -n $stated && -n $stated_rms ]] || { cat "$work/transfer.log"; echo "no stated error"; exit 1; }
blender --background --factory-startup --python-exit-code 1 --python "$repo/tests/blender/test_animated_glb.py" -- "$work/walk.glb" "$work/frames" "$stated" "$stated_rms"
