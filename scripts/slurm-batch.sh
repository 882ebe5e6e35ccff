#!/usr/bin/env bash
# Slurm job array for one large batch (docs/scale-out.md): task k of N runs shard k/N, the last step
# merges. Submit from the repository root:
#
#   N=64 sbatch --array=1-64 scripts/slurm-batch.sh DESIGN CASES.csv RESULTS_DIR [extra batch options]
#   # when all tasks are done:
#   build/moorspec batch-merge RESULTS_DIR/shard-*-of-64.csv --out RESULTS_DIR/results.csv
#
#SBATCH --job-name=moorspec-batch
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=moorspec-batch-%A_%a.log
set -euo pipefail
design="$1"; cases="$2"; out_dir="$3"; shift 3
count="${N:?set N to the array size (the number of shards)}"
k="${SLURM_ARRAY_TASK_ID:?run as a Slurm job array: sbatch --array=1-N}"
mkdir -p "$out_dir"
build/moorspec batch "$design" --cases "$cases" --shard "$k/$count" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --quiet --out "$out_dir/shard-$k-of-$count.csv" "$@"
