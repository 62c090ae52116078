# Sourced by the ablation scripts: train_stage OUT STAGE [FLAGS...] runs one stage of
# `skinpose train` for $steps steps with the caller's "${common[@]}" flags, resumed if its
# checkpoint exists, skipped when its model is written. THREADS=N sets its threads (default 2).
train_stage() {
  local model=$1 stage=$2
  shift 2
  [[ -f $model ]] && return
  local resume=()
  [[ -f $model.ckpt ]] && resume=(--resume)
  ./build/apps/skinpose/skinpose --threads "${THREADS:-2}" train --out "$model" --stage "$stage" --steps "$steps" "${common[@]}" "${resume[@]}" "$@"
}
