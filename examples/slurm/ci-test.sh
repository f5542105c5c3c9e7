#!/usr/bin/env bash
# Integration test on a real, local Slurm: the job-array scripts run a small
# sweep in shards, the dependent merge job combines them, and the merged
# points.csv must be byte-identical to a single-process run. Installs
# slurm-wlm and munge if missing, starts a one-node cluster on 127.0.0.1 and
# stops every daemon it started, pass or fail.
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

sweep="$root/sweeps/small_angle.toml"
"$TRICYCLIC_COMPARE" sweep "$sweep" --out "$work/single" 2> /dev/null
ids=$("$root/examples/slurm/submit.sh" "$sweep" "$work/sharded" 4)
echo "slurm: $ids"
merge=$(echo "$ids" | sed -E 's/.*merge job ([0-9]+).*/\1/')
for _ in $(seq 600); do
    [ -f "$work/sharded/points.csv" ] && ! squeue -h -j "$merge" 2> /dev/null | grep -q . && break
    sleep 0.2
done
status=0
if cmp "$work/single/points.csv" "$work/sharded/points.csv"; then
    echo "slurm job array: merged points.csv is byte-identical to the single-process run"
    echo "slurm: 1 passed, 0 failed"
else
    echo "slurm job array: merged points.csv differs (or is missing); logs in $work" >&2
    cat "$work"/sharded/slurm-*.out >&2 || true
    echo "slurm: 0 passed, 1 failed"
    status=1
fi
exit $status
