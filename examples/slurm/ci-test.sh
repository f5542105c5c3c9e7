#!/usr/bin/env bash
# Integration test on a real, local Slurm: the guide's Slurm block (docs/guide.md,
# Sweeps on a cluster), run as written by tools/doc-examples/run.sh --slurm,
# submits a small sweep as a job array of shards and the dependent merge job
# that combines them, and the merged points.csv must be byte-identical to a
# single-process run. Installs slurm-wlm and munge if missing, starts a
# one-node cluster on 127.0.0.1 and stops every daemon it started, pass or
# fail.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)

if ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
    (apt-get install -y slurm-wlm munge > /dev/null 2>&1) ||
        (apt-get update > /dev/null && apt-get install -y slurm-wlm munge > /dev/null)
fi
cargo build --release --bin tricyclic-compare
export TRICYCLIC_COMPARE="$root/target/release/tricyclic-compare"

work=$(mktemp -d /tmp/tricyclic-slurm.XXXXXX)
cleanup() {
    "$root/examples/slurm/local-cluster.sh" stop "$work/cluster" || true
}
trap cleanup EXIT
eval "$("$root/examples/slurm/local-cluster.sh" start "$work/cluster")"

# The guide's block submits sweeps/small_angle.toml as a 4-task array, and
# its merge, into my-study/small-angle-slurm of a scratch copy of the
# repository (the one run.sh makes in $work/doc/repo).
"$root/tools/doc-examples/run.sh" --slurm "$work/doc"
merged="$work/doc/repo/my-study/small-angle-slurm"
"$TRICYCLIC_COMPARE" sweep "$root/sweeps/small_angle.toml" --out "$work/single" 2> /dev/null
echo "slurm: $(cat "$work"/doc/logs/*.log)"
# Every job on this cluster is the block's: done when the queue is empty.
for _ in $(seq 600); do
    [ -f "$merged/points.csv" ] && ! squeue -h 2> /dev/null | grep -q . && break
    sleep 0.2
done
status=0
if cmp "$work/single/points.csv" "$merged/points.csv"; then
    echo "slurm job array: merged points.csv is byte-identical to the single-process run"
    echo "slurm: 1 passed, 0 failed"
else
    echo "slurm job array: merged points.csv differs (or is missing); logs in $work" >&2
    cat "$merged"/slurm-*.out >&2 || true
    echo "slurm: 0 passed, 1 failed"
    status=1
fi
exit $status
