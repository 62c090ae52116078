#!/usr/bin/env bash
# Starts N local ranks of one data-parallel `skinpose train` run (docs/distributed_training.md):
# torchrun's environment (WORLD_SIZE, RANK, MASTER_ADDR, MASTER_PORT) for each, the cores split
# evenly between them (--threads), rank 0's output on this terminal, the others' in OUT.rankR.log
# beside the model. If a rank fails, the others are stopped and the script fails with its code.
# Usage: scripts/train_distributed.sh N TRAIN_ARGS...   (TRAIN_ARGS as for `skinpose train`,
#        with --out; SKINPOSE=path overrides the binary, MASTER_PORT the port)
set -euo pipefail
cd "$(dirname "$0")/.."
skinpose=${SKINPOSE:-./build/apps/skinpose/skinpose}
world=${1:?usage: scripts/train_distributed.sh N TRAIN_ARGS...}
shift
[[ $world =~ ^[1-9][0-9]*$ ]] || { echo "train_distributed: N must be a positive integer, got '$world'" >&2; exit 2; }
out=""
args=("$@")
for ((i = 0; i < ${#args[@]}; ++i)); do
  [[ ${args[i]} == --out ]] && out=${args[i + 1]:-}
  [[ ${args[i]} == --out=* ]] && out=${args[i]#--out=}
done
[[ -n $out ]] || { echo "train_distributed: --out is required" >&2; exit 2; }
threads=$(( $(nproc) / world ))
(( threads >= 1 )) || threads=1
port=${MASTER_PORT:-$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')}

pids=()
stop_all() { for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done; }
trap stop_all INT TERM
for ((rank = world - 1; rank >= 0; --rank)); do
  export WORLD_SIZE=$world RANK=$rank MASTER_ADDR=127.0.0.1 MASTER_PORT=$port
  if (( rank == 0 )); then
    "$skinpose" --threads "$threads" train "$@" &
  else
    "$skinpose" --threads "$threads" train "$@" > "$out.rank$rank.log" 2>&1 &
  fi
  pids+=($!)
done
status=0
# A rank that fails makes the others fail within --dist-timeout; stop them at once instead.
for pid in "${pids[@]}"; do
  code=0
  wait "$pid" || code=$?
  if (( code != 0 )); then
    (( status != 0 )) || status=$code
    stop_all
  fi
done
exit "$status"
