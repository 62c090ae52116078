#!/usr/bin/env bash
# The real animal of issue 17 (docs/animals.md): 0 A.D.'s horse, posed by its own walk, trot
# and gallop (`skinpose eval --real`), with a picture per clip. Debian's 0ad-data (1.38 GB,
# CC-BY-SA 3.0, Wildfire Games; scripts/zero_ad_art.sh fetches it) holds the game's art; the
# horse's mesh and three animations are unzipped from it, each clip in its own folder beside a
# copy of the mesh. Nothing is copied into the project.
# Usage: scripts/real_animals.sh [OUT_DIR] [MODEL...]   (default: runs/animals, models/skinpose-quadruped.pt)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/animals}
shift || true
skinpose=./build/apps/skinpose/skinpose
source scripts/zero_ad_art.sh
zip=$(zero_ad_zip "$out")
characters=()
for clip in walk trot gallop; do
  characters+=("$(zero_ad_character "$zip" "$out" "horse_$clip" horse "quadraped/horse_$clip")")
done
models=()
for model in "${@:-models/skinpose-quadruped.pt}"; do models+=(--model "$model"); done
"$skinpose" --threads "${THREADS:-2}" eval --real "${characters[@]}" "${models[@]}" --picture "$out/pictures" --json "$out/report.json"
