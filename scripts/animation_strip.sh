#!/usr/bin/env bash
# docs/images/animation_strip.png, the README's picture of an animation retargeted onto a
# character unlike MakeHuman's: assimp's BCN_Epileptic.X (Debian's assimp-testmodels, BSD)
# posed like every frame of the bundled animated example (examples/bodies/motion_1.glb), 5
# frames a second; the strip shows BCN at rest, then every third frame.
# Usage: scripts/animation_strip.sh [OUT.png]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=${SKINPOSE:-./build/apps/skinpose/skinpose}
out=${1:-docs/images/animation_strip.png}
bcn=/usr/share/assimp/models/X/BCN_Epileptic.X
[[ -f $bcn ]] || { echo "animation_strip: $bcn not found (Debian: apt-get install assimp-testmodels)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$skinpose" --threads 2 transfer --source "$bcn" --reference-sequence examples/bodies/motion_1.glb --fps 5 -o "$work/frames"
"$skinpose" render "$bcn" "$work"/frames/{0001,0004,0007,0010,0013,0016}.obj -o "$out" --height 300
echo "animation_strip: wrote $out"
