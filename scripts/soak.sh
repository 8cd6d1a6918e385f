#!/usr/bin/env bash
# Soak test: RUNS planning runs (default 1000) over the reference problems, round robin, each with
# its own seed, every plan re-verified with `cmgp check`.
#   scripts/soak.sh [RUNS]
# Environment:
#   CMGP             the cmgp executable (default: <repo>/build/cmgp)
#   SOAK_TIME_LIMIT  --time-limit of each run in seconds (default 10)
#   SOAK_SEED        seed of the first run; run i uses SOAK_SEED + i (default 1)
#   SOAK_PLANNER     --planner (default ContactModeRRT)
#   SOAK_JOBS        runs in parallel (default 1; the planner is single-threaded)
#   SOAK_DIR         where plans of failed runs and the result table are kept (default: a new temp dir)
# Per problem it reports runs, solved (exit 0), unsolved (exit 2, a plan with "solved": false is
# still written and checked), crashes (exit 3, a signal, or a hang past 3 x the time limit + 60 s),
# bad input (exit 1) and check failures (`cmgp check` exit != 0). Exit status 0 when there were no
# crashes, no bad input and no check failures; 1 otherwise.
set -euo pipefail

runs="${1:-1000}"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmgp="${CMGP:-$repo/build/cmgp}"
limit="${SOAK_TIME_LIMIT:-10}"
seed0="${SOAK_SEED:-1}"
planner="${SOAK_PLANNER:-ContactModeRRT}"
jobs="${SOAK_JOBS:-1}"
dir="${SOAK_DIR:-$(mktemp -d /tmp/cmgp-soak.XXXXXX)}"
mkdir -p "$dir/failed"
[ -x "$cmgp" ] || { echo "soak: $cmgp is not an executable (set CMGP)" >&2; exit 1; }

mapfile -t problems < <(ls "$repo"/examples/problems/*.yaml | sort)
hang=$(awk -v t="$limit" 'BEGIN { printf "%d", 3 * t + 60 }')

# One run: prints "problem seed plan_exit check_exit seconds" (check_exit "-" when no plan was written).
one_run() {
  local i="$1" seed="$2" problem="$3" name plan start end code=0 check=-
  name="$(basename "$problem" .yaml)"
  plan="$dir/run$i.json"
  start=$(date +%s.%N)
  timeout -k 10 "$hang" "$cmgp" plan "$problem" --seed "$seed" --time-limit "$limit" --planner "$planner" \
    --quiet --out "$plan" 2>"$dir/run$i.err" || code=$?
  end=$(date +%s.%N)
  if [ "$code" -eq 0 ] || [ "$code" -eq 2 ]; then
    check=0
    "$cmgp" check "$problem" "$plan" >"$dir/run$i.check" 2>&1 || check=$?
  fi
  local failed=0
  if [ "$code" -ne 0 ] && [ "$code" -ne 2 ]; then failed=1; fi
  if [ "$check" != - ] && [ "$check" != 0 ]; then failed=1; fi
  if [ "$failed" -eq 1 ]; then
    for f in "$plan" "$dir/run$i.err" "$dir/run$i.check"; do [ -e "$f" ] && mv "$f" "$dir/failed/"; done
  fi
  rm -f "$plan" "$dir/run$i.err" "$dir/run$i.check"
  printf '%s %d %d %s %s\n' "$name" "$seed" "$code" "$check" "$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')"
}
export -f one_run
export dir cmgp limit planner hang

results="$dir/results.txt"
: >"$results"
echo "soak: $runs runs of $planner, --time-limit $limit s, seeds $seed0..$(( seed0 + runs - 1 )), $jobs job(s), in $dir"
for (( i = 0; i < runs; ++i )); do
  echo "$i $(( seed0 + i )) ${problems[$(( i % ${#problems[@]} ))]}"
done | xargs -P "$jobs" -L 1 bash -c 'one_run "$@"' _ >>"$results"

printf '%-28s %5s %7s %9s %8s %4s %11s %8s %8s\n' problem runs solved unsolved crashes bad check-fail mean-s max-s
awk '
  { p = $1; n[p]++; t[p] += $5; if ($5 > m[p]) m[p] = $5
    if ($3 == 0) solved[p]++; else if ($3 == 2) unsolved[p]++; else if ($3 == 1) bad[p]++; else crash[p]++
    if ($4 != "-" && $4 != 0) fail[p]++ }
  END { for (p in n) printf "%-28s %5d %7d %9d %8d %4d %11d %8.2f %8.2f\n", p, n[p], solved[p], unsolved[p], crash[p], bad[p], fail[p], t[p] / n[p], m[p] }
' "$results" | sort
awk '
  { n++; if ($3 == 0) s++; else if ($3 == 2) u++; else if ($3 == 1) b++; else c++; if ($4 != "-" && $4 != 0) f++ }
  END { printf "%-28s %5d %7d %9d %8d %4d %11d\n", "total", n, s, u, c, b, f }
' "$results"
for f in "$dir"/failed/*; do [ -e "$f" ] && echo "soak: kept from a failed run: $f"; done
# Crashes (exit 3, signals, hangs), bad input and check failures must all be zero.
awk '($3 != 0 && $3 != 2) || ($4 != "-" && $4 != 0) { bad = 1 } END { exit bad }' "$results"
