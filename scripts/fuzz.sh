#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for SECONDS (default 60).
#   scripts/fuzz.sh [SECONDS]
# The build tree is the fuzz tree of scripts/sanitizer-trees.sh (CMGP_FUZZ_BUILD_DIR, default
# <repo>/build-fuzz). Environment: CMGP_FUZZ_WORK_DIR (corpora and crash artifacts; default: <build dir>/fuzz-work),
# CMGP_JOBS (build jobs, default 2).
# Seeds: examples/problems/*.yaml and fuzz/corpus/problem/ for the problem loader; fuzz/corpus/plan/ for
# the plan reader. New inputs are kept in the work dir, so later runs continue from them.
# Exit status: 0 when no target crashed, 1 otherwise (the crashing inputs are listed; each one
# becomes a regression test in tests/io/).
set -euo pipefail

seconds="${1:-60}"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=scripts/sanitizer-trees.sh
source "$repo/scripts/sanitizer-trees.sh"
build="$fuzz_build"
work="${CMGP_FUZZ_WORK_DIR:-$build/fuzz-work}"
jobs="${CMGP_JOBS:-2}"

configure_fuzz_tree
cmake --build "$build" --target ProblemLoaderFuzzer PlanReaderFuzzer -j"$jobs"

# Undefined behaviour is a crash, not a warning; leaks are reported at exit of each input batch.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"

failed=0
run() {
  local name="$1" dict="$2"; shift 2
  local corpus="$work/corpus/$name" artifacts="$work/artifacts/$name/"
  mkdir -p "$corpus" "$artifacts"
  echo "== $name: ${seconds} s"
  if ! "$build/fuzz/$name" -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
      -dict="$dict" -artifact_prefix="$artifacts" "$corpus" "$@" >"$work/$name.log" 2>&1; then
    failed=1
    echo "$name: CRASH (log: $work/$name.log); inputs:" "$artifacts"*
  fi
  grep -E "^stat::(number_of_executed_units|new_units_added|peak_rss_mb)" "$work/$name.log" || true
}

run ProblemLoaderFuzzer "$repo/fuzz/problem.dict" "$repo/examples/problems" "$repo/fuzz/corpus/problem"
run PlanReaderFuzzer "$repo/fuzz/plan.dict" "$repo/fuzz/corpus/plan"
exit "$failed"
