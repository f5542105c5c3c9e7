#!/usr/bin/env bash
# Runs every shell line of the user documentation as written: every ```sh
# block of README.md, docs/guide.md and docs/reference/*.md, in file order,
# each with `bash -euo pipefail`, and every `$ ` line of a ```text block,
# whose output must be exactly the lines shown below it. Fails naming the
# file and the line (docs/development.md, The documentation's checks).
#
#   tools/doc-examples/run.sh                  every block but the Slurm ones
#   tools/doc-examples/run.sh --slurm DIR      the ```sh slurm blocks only, in
#                                              DIR (examples/slurm/ci-test.sh
#                                              runs them on its local Slurm)
#
# Needs the release build (./target/release/tricyclic-compare; CI runs this
# after the main job has built it).
#
# Where the blocks run:
# - README.md's blocks set the repository up (build, test, install), so they
#   run in the repository's folder, with CARGO_INSTALL_ROOT in a scratch
#   folder: its `cargo install --locked --path crates/compare` puts
#   `tricyclic-compare` on PATH there, and it must be the same file as
#   ./target/release/tricyclic-compare. They must leave `git status` as it
#   was.
# - Every other block runs in a scratch copy of cases/, sweeps/ and
#   examples/, one after the other in the same copy (a later block may use
#   an earlier one's files), with that `tricyclic-compare` on PATH; no block
#   may write into results/ or change cases/ there.
#
# What is not run here, by exact match of the whole command (a trailing
# comment aside), and where it is covered instead:
# - `cargo run --release --bin tricyclic-compare -- run-all` and
#   `cargo test --workspace`: the README's two set-up commands, which .ci/run
#   runs literally before this script;
# - `pip install ./crates/python`: the guide's From Python section; .ci/run
#   runs it in a fresh virtual environment after this script, and then the
#   section's Python example (crates/python/tests/test_guide_example.py).
# - ```sh slurm blocks need a Slurm: examples/slurm/ci-test.sh, which CI runs
#   on a one-node Slurm, runs them with --slurm and checks their result.
#
# Every other fenced block must say what it is: `sh` (run), `text` (output,
# with `$ ` lines run), or a language that is not shell (`toml`, `python`,
# ...). An unmarked block or one marked bash, shell, console or zsh is an
# error, so that no shell line escapes being run.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)

mode=all
work=
if [ "${1:-}" = "--slurm" ]; then
    mode=slurm
    work=${2:?usage: run.sh --slurm DIR}
    mkdir -p "$work"
    work=$(cd "$work" && pwd)
elif [ $# -gt 0 ]; then
    echo "usage: $0 [--slurm DIR]" >&2
    exit 2
fi

bin="$root/target/release/tricyclic-compare"
if [ ! -x "$bin" ]; then
    echo "doc-examples: $bin is missing: build it first (cargo build --release)" >&2
    exit 1
fi

exempt=(
    'cargo run --release --bin tricyclic-compare -- run-all'
    'cargo test --workspace'
    'pip install ./crates/python'
)

if [ -z "$work" ]; then
    work=$(mktemp -d /tmp/doc-examples.XXXXXX)
    trap 'rm -rf "$work"' EXIT
fi
repo="$work/repo"
blocks="$work/blocks"
logs="$work/logs"
rm -rf "$repo" "$blocks" "$logs"
mkdir -p "$repo" "$blocks" "$logs"
cp -R cases sweeps examples "$repo/"

docs=(README.md docs/guide.md)
for f in docs/reference/*.md; do
    docs+=("$f")
done

# Every fenced block, in order, as blocks/NNNN.body (its lines, the fence's
# indentation removed) and blocks/NNNN.meta (file, line of the opening
# fence, info string). An unclosed fence is an error.
n=0
for file in "${docs[@]}"; do
    open=no
    number=0
    while IFS= read -r line || [ -n "$line" ]; do
        number=$((number + 1))
        if [ "$open" = no ]; then
            if [[ $line =~ ^(\ {0,3})(\`{3,}|~{3,})(.*)$ ]]; then
                indent=${BASH_REMATCH[1]}
                fence=${BASH_REMATCH[2]}
                info=${BASH_REMATCH[3]}
                info=${info#"${info%%[![:space:]]*}"}
                info=${info%"${info##*[![:space:]]}"}
                # A backtick fence's info string has no backtick (CommonMark).
                [[ $fence == \`* && $info == *\`* ]] && continue
                open=yes
                start=$number
                n=$((n + 1))
                body=$(printf '%s/%04d.body' "$blocks" "$n")
                printf '%s\t%d\t%s\n' "$file" "$start" "$info" > "${body%.body}.meta"
                : > "$body"
            fi
        else
            if [[ $line =~ ^\ {0,3}(\`{3,}|~{3,})[[:space:]]*$ ]] &&
                [ "${BASH_REMATCH[1]:0:1}" = "${fence:0:1}" ] &&
                [ ${#BASH_REMATCH[1]} -ge ${#fence} ]; then
                open=no
                continue
            fi
            [ "${line:0:${#indent}}" = "$indent" ] && line=${line:${#indent}}
            printf '%s\n' "$line" >> "$body"
        fi
    done < "$file"
    if [ "$open" = yes ]; then
        echo "doc-examples: $file:$start: a fenced block is never closed" >&2
        exit 1
    fi
done

is_exempt() {
    local command=${1%%#*}
    command=${command#"${command%%[![:space:]]*}"}
    command=${command%"${command##*[![:space:]]}"}
    local e
    for e in "${exempt[@]}"; do
        [ "$command" = "$e" ] && return 0
    done
    return 1
}

failures=()
fail() {
    echo "doc-examples: $1" >&2
    failures+=("$1")
}

# The binary the blocks call: the README's install, or (before it, and in
# --slurm mode) the release build itself.
export CARGO_INSTALL_ROOT="$work/cargo"
mkdir -p "$work/bin"
ln -sf "$bin" "$work/bin/tricyclic-compare"
path_before=$PATH
export PATH="$work/bin:$path_before"

# Runs the sh block $2 (from file $3, opening fence at line $4) in folder $1.
run_block() {
    local dir=$1 body=$2 file=$3 start=$4 script="$work/block.sh" at="$work/failed-at"
    rm -f "$at"
    {
        printf "trap 'echo \$LINENO > \"%s\"' ERR" "$at"
        for ((k = 1; k < start; k++)); do printf '\n'; done
        printf '\n'
        while IFS= read -r line || [ -n "$line" ]; do
            if is_exempt "$line"; then
                echo ": exempt, run by .ci/run"
            else
                printf '%s\n' "$line"
            fi
        done < "$body"
    } > "$script"
    local log="$logs/$(basename "$body" .body).log"
    if ! (cd "$dir" && bash -euo pipefail "$script") > "$log" 2>&1; then
        local line=$start
        [ -f "$at" ] && line=$(cat "$at")
        sed 's/^/    /' "$log" >&2
        fail "$file:$line: the block at line $start failed"
        return 1
    fi
}

# Runs each `$ ` line of the text block $1 (from file $2, fence at line $3)
# in the scratch copy and compares its output with the lines shown.
run_transcript() {
    local body=$1 file=$2 start=$3
    local -a lines=()
    mapfile -t lines < "$body"
    local i=0 n=${#lines[@]}
    while [ $i -lt $n ]; do
        if [[ ${lines[$i]} != '$ '* ]]; then
            i=$((i + 1))
            continue
        fi
        local at=$((start + 1 + i)) command=${lines[$i]#\$ }
        while [[ $command == *\\ ]] && [ $((i + 1)) -lt $n ]; do
            i=$((i + 1))
            command="${command}"$'\n'"${lines[$i]}"
        done
        i=$((i + 1))
        local expected="$work/expected" actual="$work/actual"
        : > "$expected"
        while [ $i -lt $n ] && [[ ${lines[$i]} != '$ '* ]]; do
            printf '%s\n' "${lines[$i]}" >> "$expected"
            i=$((i + 1))
        done
        if ! (cd "$repo" && bash -euo pipefail -c "$command") > "$actual" 2> "$work/stderr"; then
            sed 's/^/    /' "$work/stderr" >&2
            fail "$file:$at: the command failed"
            continue
        fi
        # Trailing blank lines are not compared.
        if ! diff -u --label "$file:$at (shown)" --label "(printed)" \
            <(sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' "$expected") \
            <(sed -e :a -e '/^\n*$/{$d;N;ba' -e '}' "$actual") >&2; then
            fail "$file:$at: the output differs from the one shown (above)"
        fi
    done
}

git_status=no
if [ "$mode" = all ] && git rev-parse --git-dir > /dev/null 2>&1; then
    git_status=yes
    status_before=$(git status --porcelain --untracked-files=all)
fi

count=0
installed=no
for meta in "$blocks"/*.meta; do
    [ -e "$meta" ] || continue
    body=${meta%.meta}.body
    IFS=$'\t' read -r file start info < "$meta"
    lang=${info%% *}
    case "$lang" in
    sh)
        if [ "$info" = "sh slurm" ]; then
            [ "$mode" = slurm ] || continue
            command -v sbatch > /dev/null ||
                { fail "$file:$start: a Slurm block, and sbatch is not on PATH"; break; }
            run_block "$repo" "$body" "$file" "$start" || break
            count=$((count + 1))
            continue
        fi
        [ "$mode" = all ] || continue
        if [ "$info" != sh ]; then
            fail "$file:$start: a block marked '$info': mark it sh (run here) or sh slurm"
            continue
        fi
        if [ "$file" = README.md ]; then
            run_block "$root" "$body" "$file" "$start" || break
            if [ "$installed" = no ] && [ -x "$CARGO_INSTALL_ROOT/bin/tricyclic-compare" ]; then
                if ! cmp -s "$CARGO_INSTALL_ROOT/bin/tricyclic-compare" "$bin"; then
                    fail "$file:$start: the installed tricyclic-compare is not ./target/release/tricyclic-compare"
                    break
                fi
                export PATH="$CARGO_INSTALL_ROOT/bin:$path_before"
                installed=yes
            fi
        else
            if [ "$installed" = no ]; then
                fail "$file:$start: README.md has no block that installs tricyclic-compare on PATH (cargo install --locked --path crates/compare)"
                break
            fi
            run_block "$repo" "$body" "$file" "$start" || break
        fi
        count=$((count + 1))
        ;;
    text)
        [ "$mode" = all ] || continue
        if grep -q '^\$ ' "$body"; then
            run_transcript "$body" "$file" "$start"
            count=$((count + 1))
        fi
        ;;
    "" | bash | shell | console | zsh | sh-session | shell-session)
        fail "$file:$start: an unmarked or '${lang:-no language}' block: mark it sh (commands, run) or text (output)"
        ;;
    *) ;;
    esac
done

if [ "$mode" = all ]; then
    if [ "$git_status" = yes ]; then
        status_after=$(git status --porcelain --untracked-files=all)
        [ "$status_after" = "$status_before" ] ||
            fail "README.md: a block changed the repository (git status before and after differ)"
    fi
    [ ! -e "$repo/results" ] ||
        fail "a block wrote into results/, which the main job and CI own: write into my-study/ (--out)"
    diff -r -q "$root/cases" "$repo/cases" > /dev/null ||
        fail "a block changed cases/: write into my-study/ instead"
    grep -q 'tools/doc-examples/run.sh --slurm' examples/slurm/ci-test.sh ||
        fail "examples/slurm/ci-test.sh no longer runs the sh slurm blocks (run.sh --slurm)"
fi

if [ "$mode" = slurm ] && [ $count -eq 0 ] && [ ${#failures[@]} -eq 0 ]; then
    fail "no sh slurm block in ${docs[*]}"
fi

if [ ${#failures[@]} -gt 0 ]; then
    echo "doc-examples: ${#failures[@]} failed:" >&2
    printf '  %s\n' "${failures[@]}" >&2
    exit 1
fi
echo "doc-examples: $count blocks ran as written ($mode)"
