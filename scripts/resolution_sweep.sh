#!/usr/bin/env bash
# The resolution sweep (docs/inference.md): the same generated pairs with source, reference
# and target at ~1k, ~3k, MakeHuman's full 13380 and subdivided ~53k vertices, each scored by
# `skinpose eval`. Usage: scripts/resolution_sweep.sh [MODEL] [PAIRS] [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
model=${1:-models/skinpose.pt}
pairs=${2:-50}
out=${3:-build/sweep}
seed=20261215  # never used for training or tuning
declare -A flags=([1k]="--vertices 1000" [3k]="--vertices 3000" [full]="--full-resolution" [53k]="--full-resolution --subdivide 1")
for name in 1k 3k full 53k; do
  # shellcheck disable=SC2086  # the flags are words
  "$skinpose" generate --out "$out/$name" --pairs "$pairs" --seed "$seed" ${flags[$name]} > /dev/null 2>&1
  echo "== $name: $("$skinpose" info "$out/$name/00000_source.obj" | awk '/vertices/ {print $2}') vertices"
  "$skinpose" eval --pairs "$out/$name" --model "$model" --json "$out/$name.json" 2> /dev/null
done
