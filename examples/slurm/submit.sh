#!/usr/bin/env bash
# Submits a sweep as a Slurm job array of N shards and a merge job that runs
# when every shard has succeeded (--dependency=afterok). Prints both job ids.
#
#   examples/slurm/submit.sh SWEEP.toml OUT N [extra sbatch options...]
#
# Set TRICYCLIC_COMPARE to the binary's path if it is not on the PATH of the
# compute nodes. OUT must be on a file system the nodes share.
set -euo pipefail

sweep=${1:?usage: submit.sh SWEEP.toml OUT N [sbatch options...]}
out=${2:?usage: submit.sh SWEEP.toml OUT N [sbatch options...]}
n=${3:?usage: submit.sh SWEEP.toml OUT N [sbatch options...]}
shift 3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
array=$(sbatch --parsable --array="0-$((n - 1))" --output="$out/slurm-%A_%a.out" "$@" \
    "$here/sweep.sbatch" "$sweep" "$out")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --output="$out/slurm-%j-merge.out" "$@" \
    "$here/merge.sbatch" "$out" "$n")
merge=${merge%%;*}
echo "array job $array ($n shards), merge job $merge"
