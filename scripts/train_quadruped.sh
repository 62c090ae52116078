#!/usr/bin/env bash
# Issue 17's animal model: the three stages on the procedural quadruped (body/quadruped_body.h),
# trained the way the human model is (scripts/train_wide.sh: a rig run, then the transfer
# re-fitted to that rig, then optionally both end to end), starting every weight that fits
# from a human model (--init-shared: the mesh encoders and skeleton convolutions carry over;
# the per-joint outputs start fresh). The pairs are the quadruped's training distribution:
# horse, dog, cat and cow blends, 40 % of them restyled (body/proportions.h: neck, head,
# ears, legs and feet scaled within 1/1.4–1.4, the trunk within 1/√1.4–√1.4, the tail down
# to 1/1.4²; since 18 Dec's fourth stretch), bone-heat weights, random poses, walk, trot and
# canter, lying, sitting and rearing; the held-out deer, geodesic weights and gallop stay for
# validation (the native tuning pairs) and the test protocol (`generate --protocol native`).
# Each run resumes from its checkpoint, so the script can be stopped and run again.
# Usage: [RANKS=N] [JOINT_STEPS=N] scripts/train_quadruped.sh HUMAN_MODEL OUT_DIR [RIG_STEPS] [TRANSFER_STEPS] [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=./build/apps/skinpose/skinpose
from=$1
out=$2
rig_steps=${3:-3000}
transfer_steps=${4:-3000}
seed=${5:-17}
ranks=${RANKS:-1}
joint_steps=${JOINT_STEPS:-0}
batch=4
(( batch % ranks == 0 )) || { echo "train_quadruped: RANKS must divide the batch of $batch" >&2; exit 2; }
mkdir -p "$out"
common=(--body quadruped --batch $(( batch / ranks )) --vertices 1000 --subsets 8 --subset-vertices 700 1500 --warmup 200
        --seed "$seed" --validation-seed 17 --validate-every 250 --validation-pairs 32 --transfer-prior skeleton_lbs
        --self-pairs 0.08 --yaw 45 --turn-around 0.15 --tilt 8 --noise 0.002 --stylised 0.4 --stylised-scale 1.4)

source scripts/train_run.sh

run "$out/rig.pt" 1 "$rig_steps" --lr-scale 5 --init-shared "$from"
(( transfer_steps > 0 )) || exit 0
run "$out/model.pt" 2 "$transfer_steps" --lr-scale 5 --init-shared "$from" --init-rigging "$out/rig.pt.best"
(( joint_steps > 0 )) || exit 0
run "$out/joint.pt" 3 "$joint_steps" --lr-scale 1 --init "$out/model.pt"
