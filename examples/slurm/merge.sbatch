#!/usr/bin/env bash
# Combines the shards of a sweep, after every array task has succeeded:
#
#   sbatch --dependency=afterok:JOBID examples/slurm/merge.sbatch OUT N
#
# Writes OUT/points.csv, byte-identical to a single-process run of the sweep.
#SBATCH --job-name=tricyclic-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%j-merge.out
set -euo pipefail

out=${1:?usage: sbatch merge.sbatch OUT N}
n=${2:?usage: sbatch merge.sbatch OUT N}
bin=${TRICYCLIC_COMPARE:-tricyclic-compare}
shards=()
for k in $(seq 0 $((n - 1))); do
    shards+=("$out/shard-$k")
done
exec "$bin" merge "${shards[@]}" --out "$out"
