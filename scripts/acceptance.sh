#!/usr/bin/env bash
# Plans every reference problem (or the PROBLEM files given) with seeds 1..SEEDS (default 10) and a
# time limit (default 30 s), checks every plan with `cmgp check`, and prints one line per run and a
# summary per problem. Extra `cmgp plan` options (e.g. `--threads 2`) go in PLAN_ARGS.
# Usage: [PLAN_ARGS=...] scripts/acceptance.sh [BUILD_DIR] [SEEDS] [TIME_LIMIT] [PROBLEM.yaml...]
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seeds=${2:-10}
limit=${3:-30}
shift $(($# < 3 ? $# : 3))
problems=("$@")
if [ "${#problems[@]}" -eq 0 ]; then problems=(examples/problems/*.yaml); fi
read -r -a plan_args <<<"${PLAN_ARGS:-}"
out=$(mktemp -d)
for problem in "${problems[@]}"; do
  name=$(basename "$problem" .yaml)
  for seed in $(seq 1 "$seeds"); do
    plan="$out/${name}_$seed.json"
    "$build/cmgp" plan "$problem" --seed "$seed" --time-limit "$limit" --quiet --out "$plan" "${plan_args[@]}"
    status=$?
    verdict=$("$build/cmgp" check "$problem" "$plan" | tail -n 1)
    python3 - "$plan" "$name" "$seed" "$status" "$verdict" <<'PY'
import json, sys
plan, name, seed, status, verdict = sys.argv[1:]
d = json.load(open(plan))
print(f"{name} seed={seed} exit={status} solved={int(d['solved'])} time={d['planner']['time_s']:.3f} "
      f"nodes={d['planner']['tree_nodes']} steps={len(d['steps'])} | {verdict}")
PY
  done
done | tee "$out/runs.txt"
python3 - "$out/runs.txt" <<'PY'
import re, statistics, sys
# The paper's success criterion: solved within this many tree nodes (1000 for problem 6).
budgets = {"inhand_t_shape": 1000}
default_budget = 200
runs = {}
for line in open(sys.argv[1]):
    m = re.match(r"(\S+) seed=\d+ exit=\d+ solved=(\d) time=([\d.]+) nodes=(\d+) steps=\d+ \| (\S+)", line)
    if m:
        gap = re.search(r"largest gap under force ([\d.e+-]+) mm", line)
        runs.setdefault(m[1], []).append((int(m[2]), float(m[3]), int(m[4]), m[5] == "valid:",
                                          float(gap[1]) if gap else 0.0))
for name, r in sorted(runs.items()):
    solved = [x for x in r if x[0]]
    times = [x[1] for x in solved] or [float("nan")]
    nodes = [x[2] for x in solved] or [float("nan")]
    budget = budgets.get(re.sub(r"^\d+_", "", name), default_budget)
    within = sum(1 for x in solved if x[2] <= budget)
    print(f"{name}: solved {len(solved)}/{len(r)}, valid {sum(x[3] for x in r)}/{len(r)}, "
          f"median time {statistics.median(times):.3f} s, max {max(times):.3f} s, median nodes {statistics.median(nodes)}, "
          f"within {budget} nodes {within}/{len(r)}, largest gap under force {max(x[4] for x in r):.3f} mm")
PY
