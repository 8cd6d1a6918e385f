#!/usr/bin/env bash
# Loading in proportion to the file (issue 17): problem 01 with N extra 1 x 1 boxes (a grid far from
# the block), loaded by `cmgp contacts ... --pose 2,1,0`, for each N given (default 10^4 10^5 10^6).
#   scripts/load-scaling.sh [N...]
# Environment: CMGP, the cmgp executable (default: <repo>/build/cmgp).
# Prints, per N: the file size, wall-clock and CPU seconds, and the peak resident memory
# (/usr/bin/time -v). Exit status 1 when a run fails.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmgp="${CMGP:-$repo/build/cmgp}"
problem="$repo/examples/problems/01_move_and_pivot_block.yaml"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Problem 01 with `count` boxes inserted after its table: 1000 to a row, 2 m apart, from (10, 10).
write_problem() {
  local count="$1" out="$2"
  awk -v count="$count" '
    { print }
    /name: table/ {
      for (i = 0; i < count; ++i)
        printf "  - {name: b%d, box: {center: [%d.0, %d.0], size: [1.0, 1.0], angle: 0.0}}\n", i, 10 + (i % 1000) * 2, 10 + int(i / 1000) * 2
    }' "$problem" >"$out"
}

printf "%10s %10s %10s %10s %12s\n" boxes "file MB" "wall s" "CPU s" "peak MB"
counts=("$@")
if [ "${#counts[@]}" -eq 0 ]; then counts=(10000 100000 1000000); fi
for n in "${counts[@]}"; do
  file="$work/boxes_$n.yaml"
  write_problem "$n" "$file"
  /usr/bin/time -v "$cmgp" contacts "$file" --pose 2,1,0 >/dev/null 2>"$work/time.txt"
  awk -v n="$n" -v bytes="$(stat -c %s "$file")" -F': ' '
    /Elapsed \(wall clock\)/ { k = split($2, t, ":"); wall = (k == 3) ? t[1] * 3600 + t[2] * 60 + t[3] : t[1] * 60 + t[2] }
    /User time/ { cpu += $2 } /System time/ { cpu += $2 }
    /Maximum resident set size/ { rss = $2 / 1024 }
    END { printf "%10d %10.1f %10.2f %10.2f %12.0f\n", n, bytes / 1e6, wall, cpu, rss }' "$work/time.txt"
  rm -f "$file"
done
