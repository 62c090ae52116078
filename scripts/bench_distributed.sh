#!/usr/bin/env bash
# Training throughput on this machine, one process against data-parallel ranks
# (docs/distributed_training.md): steps/s and pairs/s of one stage, timed from the training
# log between step 10 and the last step (start-up and the first steps' warm-up left out).
# Rows: 1 process x all cores at batch B; N processes x (cores/N) threads at batch B/N each
# (the same global batch); N processes at batch B each (N times the pairs per step).
# Usage: scripts/bench_distributed.sh [N=2] [STEPS=60] [STAGE=1] [B=4] [TRAIN_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=${SKINPOSE:-./build/apps/skinpose/skinpose}
world=${1:-2}
steps=${2:-60}
stage=${3:-1}
batch=${4:-4}
shift $(( $# < 4 ? $# : 4 ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(--stage "$stage" --steps "$steps" --validate-every 100000 --validation-pairs 1 --seed 5 "$@")

rate() {  # LOG PAIRS_PER_STEP: "steps/s pairs/s" between step 10 and the last
  python3 - "$1" "$2" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if '"validation"' not in l]
first = next(r for r in rows if r["step"] >= 10)
last = rows[-1]
steps = (last["step"] - first["step"]) / (last["seconds"] - first["seconds"])
print(f"{steps:.3f} {steps * int(sys.argv[2]):.2f}")
PY
}

printf '%-38s %9s %9s\n' "configuration" "steps/s" "pairs/s"
"$skinpose" --threads "$(nproc)" train --out "$work/one.pt" --batch "$batch" "${common[@]}" > /dev/null 2>&1
read -r s p < <(rate "$work/one.pt.log.jsonl" "$batch")
printf '%-38s %9s %9s\n' "1 process x $(nproc) threads, batch $batch" "$s" "$p"
half=$(( batch / world > 0 ? batch / world : 1 ))
SKINPOSE=$skinpose scripts/train_distributed.sh "$world" --out "$work/split.pt" --batch "$half" "${common[@]}" > /dev/null 2>&1
read -r s p < <(rate "$work/split.pt.log.jsonl" $(( half * world )))
printf '%-38s %9s %9s\n' "$world processes x $(( $(nproc) / world )) threads, batch $half each" "$s" "$p"
SKINPOSE=$skinpose scripts/train_distributed.sh "$world" --out "$work/more.pt" --batch "$batch" "${common[@]}" > /dev/null 2>&1
read -r s p < <(rate "$work/more.pt.log.jsonl" $(( batch * world )))
printf '%-38s %9s %9s\n' "$world processes x $(( $(nproc) / world )) threads, batch $batch each" "$s" "$p"
