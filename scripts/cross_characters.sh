#!/usr/bin/env bash
# The cross-character benchmark (issue 38 §1, docs/real_characters.md): every character at rest
# posed like frames of every other's animation, scored by limb direction from each file's own
# skin (`skinpose eval --cross`), with a contact sheet of the ten worst pairs. The characters
# are the real-character benchmark's, from Debian packages (scripts/packaged_characters.sh);
# 0 A.D.'s people come with the game's biped skeleton beside them, which
# names their bones. Nothing is copied into the project.
# Usage: scripts/cross_characters.sh [OUT_DIR] [MODEL...]   (default: runs/cross, the shipped model)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/cross}
shift || true
skinpose=${SKINPOSE:-./build/apps/skinpose/skinpose}
source scripts/packaged_characters.sh
characters=$(packaged_characters "$out")
people=()
if [[ ${ZERO_AD:-1} == 1 ]]; then  # a 1.38 GB download the first time (ZERO_AD=0 skips them)
  source scripts/zero_ad_art.sh
  zip=$(zero_ad_zip "${ZERO_AD_DIR:-$out}")
  mapfile -t people < <(zero_ad_people "$zip" "$out/zero_ad" biped)
fi
models=()
for model in "$@"; do models+=(--model "$model"); done
"$skinpose" --threads "${THREADS:-2}" eval --cross "$characters" "${people[@]}" "${models[@]}" --cross-frames "${FRAMES:-3}" \
  --worst "$out/worst.png" --json "$out/report.json"
