#!/usr/bin/env bash
# The paper's Table 3 on our data: Sparse-Softmax keeps the network's own top k joints per
# vertex (FULL) or, while the rig trains, the ground truth's (GTidx, `--gt-topk-index`). Both
# train at one equal budget (stage 1 then stage 2, STEPS each) with eq. (17) alone, as in the
# paper (`--paper-weight-loss`), and the paper's decoder form, then are scored together by
# `skinpose eval` on the test pairs; the skinning weight loss curves of stage 1 are drawn by
# `skinpose plot`. Every stage resumes from its checkpoint, so the script can be run again.
# Usage: [THREADS=N] scripts/train_gt_index.sh [STEPS] [OUT_DIR] [TEST_PAIRS_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
steps=${1:-400}
out=${2:-build/gt_index}
test_pairs=${3:-$out/test200}
mkdir -p "$out"
common=(--batch 4 --vertices 1000 --lr-scale 10 --validate-every 100 --validation-pairs 16 --paper-weight-loss)

# shellcheck source=train_stage.sh
source scripts/train_stage.sh

train_stage "$out/full.stage1.pt" 1
train_stage "$out/gtidx.stage1.pt" 1 --gt-topk-index
for name in full gtidx; do
  train_stage "$out/$name.pt" 2 --init-rigging "$out/$name.stage1.pt.best" --transfer-prior source
done

if [[ ! -d $test_pairs ]]; then
  "$skinpose" generate --out "$test_pairs" --pairs 200 --seed 20261213 --vertices 1000 > /dev/null  # the test seed
fi
"$skinpose" plot "$out/full.stage1.pt.log.jsonl" "$out/gtidx.stage1.pt.log.jsonl" --stage 1 --key weights --smooth 9 \
  --title "Skinning weight loss, stage 1" -o "$out/weight_loss.png"
"$skinpose" --threads "${THREADS:-2}" eval --pairs "$test_pairs" --model "$out/full.pt" --model "$out/gtidx.pt" --json "$out/table3.json"
