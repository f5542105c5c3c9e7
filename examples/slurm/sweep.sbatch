#!/usr/bin/env bash
# One shard of a tricyclic-compare sweep, as a Slurm job-array task.
# Submit with submit.sh (which also queues the merge), or by hand:
#
#   sbatch --array=0-15 examples/slurm/sweep.sbatch sweeps/envelope.toml out/envelope
#
# Task K of an array of N runs the points whose index is K modulo N into
# OUT/shard-K; merge.sbatch combines the shards into OUT/points.csv.
#SBATCH --job-name=tricyclic-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

sweep=${1:?usage: sbatch --array=0-(N-1) sweep.sbatch SWEEP.toml OUT}
out=${2:?usage: sbatch --array=0-(N-1) sweep.sbatch SWEEP.toml OUT}
: "${SLURM_ARRAY_TASK_ID:?run this as a Slurm job array (sbatch --array=0-(N-1))}"
: "${SLURM_ARRAY_TASK_COUNT:?run this as a Slurm job array (sbatch --array=0-(N-1))}"
bin=${TRICYCLIC_COMPARE:-tricyclic-compare}

# --resume: a requeued or restarted task runs only its missing points.
resume=()
if [ -f "$out/shard-$SLURM_ARRAY_TASK_ID/points.journal.csv" ]; then
    resume=(--resume)
fi
exec "$bin" sweep "$sweep" \
    --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --out "$out/shard-$SLURM_ARRAY_TASK_ID" \
    "${resume[@]}"
