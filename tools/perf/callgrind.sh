#!/usr/bin/env bash
# The 6-DOF's cost in instructions (callgrind), which does not depend on the
# machine's load: the three figures of docs/development.md's benchmark
# section.
#
#   1. instructions per right-hand side: the equations of motion's inclusive
#      instructions in the Table I 0-3 s run over its evaluations;
#   2. run over right-hand side: the run's instructions (the process less the
#      same command with --t-end 0.01) over those of its right-hand sides;
#   3. instructions per sweep point: a 10 x 10 sweep of the same case over
#      alpha0 and spin on one thread less a 1-point sweep, over 99.
#
# Usage: tools/perf/callgrind.sh [BINARY]   (default: target/release/tricyclic-compare,
# built first). Needs valgrind (Debian: apt-get install valgrind).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
if ! command -v valgrind > /dev/null; then
    echo "tools/perf/callgrind.sh: valgrind is not installed (Debian: apt-get install valgrind)" >&2
    exit 2
fi
bin=${1:-}
if [ -z "$bin" ]; then
    cargo build --release --quiet --bin tricyclic-compare
    bin=target/release/tricyclic-compare
fi
bin=$(realpath "$bin")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case_file=$root/cases/vaughn1968_tricyclic_3s.toml
rhs_symbol='NonRolling as sixdof::integrator::Dynamics<14_usize>>::derivative_into'

# Instructions of a callgrind run ($1: output file), and the inclusive
# instructions of the right-hand side in it.
total() { sed -n 's/^summary: //p' "$1"; }
inclusive() {
    callgrind_annotate --inclusive=yes "$1" 2> /dev/null |
        grep -F "$rhs_symbol" | head -1 | awk '{gsub(",", "", $1); print $1}'
    true
}
profile() { # $1: output file, then the command's arguments
    local out=$1
    shift
    valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" "$@" > "$out.stdout" 2> "$out.stderr"
}

profile "$work/full" sixdof "$case_file"
# The process without the run: --t-end 0.01 is refused (the grid's spacing
# is 0.05 s) after the same start-up, reading and checking.
profile "$work/short" sixdof "$case_file" --t-end 0.01 || true
evals=$(sed -n 's/.* \([0-9][0-9]*\) right-hand-side evaluations.*/\1/p' "$work/full.stdout")
run=$(( $(total "$work/full") - $(total "$work/short") ))
rhs_full=$(inclusive "$work/full")
rhs_short=$(inclusive "$work/short")
rhs=$(( rhs_full - ${rhs_short:-0} ))

for n in 10 1; do
    cat > "$work/sweep$n.toml" <<TOML
name = "callgrind-$n"
description = "Table I 0-3 s over alpha0 and spin"
base = "$case_file"

[[axes]]
path = "initial.alpha_deg"
linspace = [1.0, 10.0, $n]

[[axes]]
path = "flight.spin_rad_s"
linspace = [30.0, 45.0, $n]
TOML
    profile "$work/sweep$n" sweep "$work/sweep$n.toml" --threads 1 --out "$work/out$n"
done
per_point=$(( ($(total "$work/sweep10") - $(total "$work/sweep1")) / 99 ))

awk -v run="$run" -v rhs="$rhs" -v rhs_full="$rhs_full" -v evals="$evals" -v point="$per_point" 'BEGIN {
    printf "Table I 0-3 s: %d right-hand sides, %.1f instructions each\n", evals, rhs_full / evals
    printf "Table I 0-3 s: the run %.3f M instructions, %.3f times its right-hand sides (%.3f M)\n", run / 1e6, run / rhs, rhs / 1e6
    printf "sweep point (10 x 10 over alpha0 and spin, one thread): %.3f M instructions\n", point / 1e6
}'
