#!/usr/bin/env bash
# Plan quality over many seeds: plans every reference problem with `cmgp plan` (the path simplifier
# on, its default budget) for seeds 1..SEEDS and prints, per problem, valid plans, runs within the
# paper's node budget, and the medians of relocations, mode switches and length before and after
# simplification (the plan's planner.simplification), of planning and simplification time.
#   scripts/plan-quality.sh [BUILD_DIR] [SEEDS] [TIME_LIMIT] [-- extra cmgp plan arguments]
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$repo/build}" seeds="${2:-100}" limit="${3:-30}"
shift $(($# < 3 ? $# : 3))
if [ "${1:-}" = "--" ]; then shift; fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for problem in "$repo"/examples/problems/*.yaml; do
  name="$(basename "$problem" .yaml)"
  for seed in $(seq 1 "$seeds"); do
    "$build/cmgp" plan "$problem" --seed "$seed" --time-limit "$limit" --quiet "$@" \
      --out "$work/$name.$seed.json" || true
  done
done
python3 - "$work" <<'PY'
import glob, json, statistics, sys, collections
# The paper's success criterion: solved within 200 tree nodes (1000 for the in-hand T).
budget = {"06_inhand_t_shape": 1000}
rows = collections.defaultdict(list)
for path in glob.glob(sys.argv[1] + "/*.json"):
    name = path.rsplit("/", 1)[1].split(".")[0]
    rows[name].append(json.load(open(path)))
median = lambda values: statistics.median(values) if values else float("nan")
print("| problem | solved and valid | within node budget | relocations before → after | mode switches before → after"
      " | length before → after | median planning time (s) | median simplification time (s) |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for name, plans in sorted(rows.items()):
    ok = [p for p in plans if p["solved"] and p.get("valid")]
    within = sum(1 for p in plans if p["solved"] and p["planner"]["tree_nodes"] <= budget.get(name, 200))
    simplified = [p["planner"]["simplification"] for p in plans if "simplification" in p["planner"]]
    pair = lambda key: f"{median([s['before'][key] for s in simplified]):g} → {median([s['after'][key] for s in simplified]):g}"
    length = (f"{median([s['before']['length'] for s in simplified]):.2f} → "
              f"{median([s['after']['length'] for s in simplified]):.2f}")
    print(f"| {name} | {len(ok)}/{len(plans)} | {within}/{len(plans)} | {pair('relocations')} | {pair('mode_switches')}"
          f" | {length} | {median([p['planner']['time_s'] for p in plans]):.3f}"
          f" | {median([s['time_s'] for s in simplified]):.3f} |")
PY
