#!/usr/bin/env bash
# The seed's Table 2 on our data: the full model and its ablations N(S), N(W), N(K), each
# trained at one equal budget (stage 1 then stage 2, STEPS each), then scored together by
# `skinpose eval` on the test pairs. Every stage resumes from its checkpoint, so the script
# can be stopped and run again. All four use the paper's decoder form (`--transfer-prior
# source`): with our skeleton-LBS prior the real weights would reach the decoder even under N(W).
# N(W) changes only the transfer branch, so it shares the full model's stage 1.
# Usage: scripts/train_ablations.sh [STEPS] [OUT_DIR] [TEST_PAIRS_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
steps=${1:-400}
out=${2:-build/ablation}
test_pairs=${3:-$out/test200}
mkdir -p "$out"
common=(--batch 4 --vertices 1000 --lr-scale 10 --validate-every 100 --validation-pairs 16)

# shellcheck source=train_stage.sh
source scripts/train_stage.sh

declare -A rig_flags=([full]="" [ns]="--plain-softmax" [nk]="--cross-entropy")
for name in full ns nk; do
  # shellcheck disable=SC2086  # the flags are words
  train_stage "$out/$name.stage1.pt" 1 ${rig_flags[$name]}
done
declare -A stage2=([full]="full:" [nw]="full:--all-ones-weights" [ns]="ns:--plain-softmax" [nk]="nk:--cross-entropy")
for name in full nw ns nk; do
  rig=${stage2[$name]%%:*}
  # shellcheck disable=SC2086
  train_stage "$out/$name.pt" 2 --init-rigging "$out/$rig.stage1.pt.best" --transfer-prior source ${stage2[$name]#*:}
done

if [[ ! -d $test_pairs ]]; then
  "$skinpose" generate --out "$test_pairs" --pairs 200 --seed 20261213 --vertices 1000 > /dev/null  # the test seed
fi
"$skinpose" --threads 2 eval --pairs "$test_pairs" --model "$out/full.pt" --model "$out/ns.pt" --model "$out/nw.pt" \
  --model "$out/nk.pt" --json "$out/table2.json"
