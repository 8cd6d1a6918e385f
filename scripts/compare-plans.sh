#!/usr/bin/env bash
# Physics unchanged: the plans of two cmgp executables, byte for byte apart from planner.time_s.
#   scripts/compare-plans.sh OLD_CMGP NEW_CMGP [SEEDS] [MAX_ITERATIONS] [PROBLEM.yaml...]
# Plans every problem (default: examples/problems/*.yaml) for seeds 1..SEEDS (default 20) with
# `cmgp plan P --seed S --max-iterations MAX_ITERATIONS` (default 2000) under both executables and
# compares the outputs with every "time_s" field (planning and simplification time) removed. Extra
# arguments for NEW_CMGP only (e.g. `--threads 1`) go in the environment variable NEW_ARGS.
# Prints one line per differing run and a summary; exit status 1 when any run differs.
set -euo pipefail

if [ "$#" -lt 2 ]; then
  echo "usage: scripts/compare-plans.sh OLD_CMGP NEW_CMGP [SEEDS] [MAX_ITERATIONS] [PROBLEM.yaml...]" >&2
  exit 1
fi
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
old="$1" new="$2" seeds="${3:-20}" iterations="${4:-2000}"
shift $(($# < 4 ? $# : 4))
problems=("$@")
if [ "${#problems[@]}" -eq 0 ]; then problems=("$repo"/examples/problems/*.yaml); fi
read -r -a new_args <<<"${NEW_ARGS:-}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The plan of one run with its wall-clock time removed (the exit status is part of the result).
plan_without_time() {
  local status=0
  "$@" --quiet >"$work/plan.json" 2>/dev/null || status=$?
  sed -E 's/"time_s":[^,}]*//g' "$work/plan.json"
  echo "exit status $status"
}

runs=0 differing=0
for problem in "${problems[@]}"; do
  for seed in $(seq 1 "$seeds"); do
    common=(plan "$problem" --seed "$seed" --max-iterations "$iterations")
    plan_without_time "$old" "${common[@]}" >"$work/old.txt"
    plan_without_time "$new" "${common[@]}" "${new_args[@]}" >"$work/new.txt"
    runs=$((runs + 1))
    if ! cmp -s "$work/old.txt" "$work/new.txt"; then
      differing=$((differing + 1))
      echo "differs: $(basename "$problem") --seed $seed"
    fi
  done
done
echo "$runs runs, $differing differing"
[ "$differing" -eq 0 ]
