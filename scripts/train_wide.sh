#!/usr/bin/env bash
# Issue 11's recipe: training on the task, not on one generator (docs/training_data.md,
# "Training on the task"). One stretch = a rig run (stage 1) then the transfer re-fitted to
# that rig (stage 2), both from the previous stretch's model, on pairs that mix our 24-joint
# LBS with MakeHuman's native 163-bone skinning, recombined and extreme poses, yaw and tilt,
# bodies turned round (30 %: real files and held-out clips face away), self pairs and 8 vertex
# subsets of 700-1500 vertices. Each run resumes from its checkpoint,
# so the script can be stopped and run again; validation covers both protocols.
# Every stretch validates on the same pairs (--validation-seed 11), so the curve is one run's;
# give each stretch its own SEED for new training pairs.
# TURN_AROUND=F sets the share of bodies turned round (default 0.3); STYLISED=F the share
# of bodies restyled to other proportions (default 0; docs/training_data.md, "Bodies");
# THICKNESS=T lets restyled bodies' limbs thicken or thin apart from their length, within
# [1/√T, T] (default 1: not drawn);
# BOXES=F the share of batches of bodies rebuilt from boxes (default 0; game characters);
# LOW_POLY=F the share of batches of low-poly bodies (default 0; docs/training_data.md).
# ARTIST=F the share of batches of artist-skinned characters from ARTIST_FOLDER (default 0;
# scripts/zero_ad_actors.sh gathers 0 A.D.'s; body/artist_body.h).
# MOCAP=F the share of poses drawn from the motion-capture clips (default 0; --mocap-poses:
# the data folder's mocap/, its tuning clips held out; body/mocap_poses.h).
# YAW=D the random turn about the vertical, up to ± D degrees (default 45; with TURN_AROUND,
# 90 covers every heading).
# LR_SCALE=F the learning rate of the rig and transfer runs, times the paper's (default 5).
# JOINT_STEPS=N adds a third run: stage 3, both networks end to end from the transfer run's
# model, at the gentler JOINT_LR_SCALE (default 1; the others run at 5): the rig then learns
# from the posed result too, not only from the true rigs.
# RANKS=N trains data-parallel in N local processes (scripts/train_distributed.sh), each with
# batch 4/N, so the pairs and the result are those of one process; on 2 cores, RANKS=2 makes
# twice the steps per second (docs/distributed_training.md). A run may resume at another N.
# SKINPOSE=PATH runs another build's binary (a copy, so that rebuilding does not change a run
# between its stages).
# Usage: [RANKS=N] [TURN_AROUND=F] [STYLISED=F] [THICKNESS=T] [BOXES=F] [LOW_POLY=F] [ARTIST=F ARTIST_FOLDER=DIR] [MOCAP=F] [YAW=D] [LR_SCALE=F] [JOINT_STEPS=N] [JOINT_LR_SCALE=F] scripts/train_wide.sh FROM_MODEL OUT_DIR [RIG_STEPS] [TRANSFER_STEPS] [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=${SKINPOSE:-./build/apps/skinpose/skinpose}
export SKINPOSE=$skinpose  # train_distributed.sh's ranks run the same binary
from=$1
out=$2
rig_steps=${3:-2500}
transfer_steps=${4:-2500}
seed=${5:-11}
ranks=${RANKS:-1}
turn_around=${TURN_AROUND:-0.3}
stylised=${STYLISED:-0}
thickness=${THICKNESS:-1}
boxes=${BOXES:-0}
low_poly=${LOW_POLY:-0}
mocap=${MOCAP:-0}
artist=${ARTIST:-0}
artist_folder=()
[[ -z ${ARTIST_FOLDER:-} ]] || artist_folder=(--artist-folder "$ARTIST_FOLDER")  # the recipe refuses ARTIST without it
yaw=${YAW:-45}
lr_scale=${LR_SCALE:-5}
joint_steps=${JOINT_STEPS:-0}
joint_lr_scale=${JOINT_LR_SCALE:-1}
batch=4
(( batch % ranks == 0 )) || { echo "train_wide: RANKS must divide the batch of $batch" >&2; exit 2; }
mkdir -p "$out"
data=(--subsets 8 --subset-vertices 700 1500 --library-poses 0.3 --recombine 0.5 --anatomical 0.15
      --native-skinning 0.5 --bone-perturbation 8 --self-pairs 0.08 --yaw "$yaw" --turn-around "$turn_around" --tilt 8 --noise 0.002
      --stylised "$stylised" --stylised-thickness "$thickness" --box-figures "$boxes" --low-poly "$low_poly" --mocap-poses "$mocap"
      --artist-characters "$artist" "${artist_folder[@]}")
common=(--batch $(( batch / ranks )) --vertices 1000 --warmup 200 --seed "$seed" --validation-seed 11 --validate-every 250
        --validation-pairs 32 --transfer-prior skeleton_lbs "${data[@]}")

source scripts/train_run.sh

run "$out/rig.pt" 1 "$rig_steps" --lr-scale "$lr_scale" --init "$from"
# The rig run's best on the native tuning pairs feeds the transfer run; TRANSFER_STEPS=0 skips it
# (the rig run's model file holds every weight).
(( transfer_steps > 0 )) || exit 0
run "$out/model.pt" 2 "$transfer_steps" --lr-scale "$lr_scale" --init "$from" --init-rigging "$out/rig.pt.best"
(( joint_steps > 0 )) || exit 0
run "$out/joint.pt" 3 "$joint_steps" --lr-scale "$joint_lr_scale" --init "$out/model.pt"
