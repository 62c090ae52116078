#!/usr/bin/env bash
# The main job on the shipped defaults: the generator makes two MakeHuman bodies (different
# shapes and poses), and the shipped model poses the first like the second; without
# MakeHuman's data, the bundled examples (examples/bodies/) stand in for them.
#   build/demo/result.obj  the source's mesh (its vertices and faces) in the reference's pose
#   build/demo/result.png  source | reference | result
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
data=${SKINPOSE_MAKEHUMAN:-../shared/data/makehuman}
out=build/demo
mkdir -p "$out"
if [[ -d $data ]]; then
  "$skinpose" generate --out "$out/pair" --pairs 1 --seed 2026 --full-resolution --body "makehuman:$data"
  source="$out/pair/00000_source.obj" reference="$out/pair/00000_reference.obj"
  echo "main job: two bodies fresh from the generator (MakeHuman's data at $data)"
else
  # No MakeHuman data: the bundled examples, which our generator made from it (examples/README.md).
  source=examples/bodies/body_full.ply reference=examples/bodies/pose_2.ply
  echo "main job: MakeHuman data not found at $data, so the bundled examples: $source posed like $reference"
fi
"$skinpose" transfer --source "$source" --reference "$reference" -o "$out/result.obj" --render "$out/result.png"
"$skinpose" info "$out/result.obj"
echo "main job: wrote $out/result.obj and $out/result.png"
