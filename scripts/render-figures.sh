#!/usr/bin/env bash
# Regenerates the README's figures: plans every reference problem with a fixed seed and writes
# docs/figures/<problem>.svg (and the plan next to it), simplified to the end (a 60 s budget, which
# it never needs). Usage: scripts/render-figures.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seed=1
mkdir -p docs/figures
for problem in examples/problems/*.yaml; do
  name=$(basename "$problem" .yaml)
  "$build/cmgp" plan "$problem" --seed "$seed" --time-limit 60 --simplify-time 60 --quiet \
    --out "docs/figures/$name.json" --svg "docs/figures/$name.svg" || echo "$name: not solved with seed $seed"
  "$build/cmgp" check "$problem" "docs/figures/$name.json" | tail -n 1
done
