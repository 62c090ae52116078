#!/usr/bin/env bash
# The real-character benchmark (docs/real_characters.md): seven humanoids from Debian packages,
# each posed by its own animation (`skinpose eval --real`), with a picture per character.
# Four come from Debian packages (scripts/packaged_characters.sh); three of 0 A.D.'s people,
# each with one of its clips, come out of 0ad-data (scripts/zero_ad_art.sh). Nothing is copied
# into the project.
# Usage: scripts/real_characters.sh [OUT_DIR] [MODEL...]   (default: runs/real, the shipped model)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/real}
shift || true
skinpose=./build/apps/skinpose/skinpose
source scripts/packaged_characters.sh
characters=$(packaged_characters "$out")
people=()
if [[ ${ZERO_AD:-1} == 1 ]]; then  # 0 A.D.'s people: a 1.38 GB download the first time (ZERO_AD=0 skips them)
  source scripts/zero_ad_art.sh
  zip=$(zero_ad_zip "$out")
  mapfile -t people < <(zero_ad_people "$zip" "$out/zero_ad")
fi
models=()
for model in "$@"; do models+=(--model "$model"); done
"$skinpose" --threads "${THREADS:-2}" eval --real "$characters" "${people[@]}" "${models[@]}" --picture "$out/pictures" --json "$out/report.json"
