#!/usr/bin/env bash
# The generated test and tuning sets the docs score (docs/shipped_model.md, inference.md,
# animals.md), made again on a fresh machine: each is `skinpose generate` with a fixed seed,
# so the files are identical wherever they are made. A set already there is kept.
# Usage: scripts/test_sets.sh [OUT_DIR]   (default: /work/sets, the folder the docs name)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/work/sets}
skinpose=./build/apps/skinpose/skinpose
mkdir -p "$out"
make_set() {
  local name=$1
  shift
  [[ -d $out/$name ]] || "$skinpose" --threads 2 generate --out "$out/$name" "$@" > /dev/null
  echo "$out/$name"
}
# People: the test sets (seeds never used in training or tuning) and the tuning sets.
make_set test_native2k_l --protocol native --pairs 100 --seed 20261216 --vertices 2000
make_set test_native13k --protocol native --pairs 50 --seed 20261217 --full-resolution
make_set test200 --pairs 200 --seed 20261213 --vertices 1000
make_set tune_native --protocol native --pairs 60 --seed 777 --vertices 2000
make_set tune_gen --pairs 60 --seed 778 --vertices 1000
# Four-legged animals, the held-out protocol: test and tuning.
make_set test_quadruped_native --body quadruped --protocol native --pairs 100 --seed 777 --vertices 2000
make_set tune_quadruped_native --body quadruped --protocol native --pairs 60 --seed 778 --vertices 2000
