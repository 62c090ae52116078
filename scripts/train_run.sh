# Sourced by the training recipes (train_wide.sh, train_quadruped.sh); needs `skinpose`, `ranks`
# and the `common` flags set. THREADS (default 2) sets the threads of a run with one rank: 1
# leaves a core to other work (with RANKS > 1, train_distributed.sh sets them).
# run OUT STAGE STEPS [FLAGS...]: one run, resumed if its checkpoint exists, skipped when done.
run() {
  local model=$1 stage=$2 steps=$3
  shift 3
  [[ -f $model ]] && return
  local resume=()
  [[ -f $model.ckpt ]] && resume=(--resume)
  local launcher=("$skinpose" --threads "${THREADS:-2}" train)
  (( ranks == 1 )) || launcher=(scripts/train_distributed.sh "$ranks")
  "${launcher[@]}" --out "$model" --stage "$stage" --steps "$steps" "${common[@]}" "${resume[@]}" "$@"
}
