#!/usr/bin/env bash
# Sanitizer jobs:
#   scripts/sanitize.sh [asan|tsan|all] [TEST...]
#   asan  builds the unit test executables with -fsanitize=address,undefined (CMGP_SANITIZE) and
#         runs each one in two gtest shards, CMGP_JOBS at a time (all of tests/**/<Name>Test.cpp
#         except the headless-browser test and PackageTest, which installs the tree and builds a
#         consumer project with the system compiler; or the TEST executables named, e.g. ModeQpTest
#         PlanCheckerTest) without the longest planning runs (GTEST_FILTER below); leak
#         suppressions: scripts/lsan.supp, documented there
#   tsan  builds ConcurrencyTest with -fsanitize=thread and runs it (suppressions:
#         scripts/tsan.supp, documented there)
#   all   both (default)
# The build trees are those of scripts/sanitizer-trees.sh. Environment: CMGP_ASAN_BUILD_DIR,
# CMGP_TSAN_BUILD_DIR, CMGP_JOBS (build and test jobs, default 2).
# Any sanitizer report aborts the test executable that triggered it (halt_on_error), which counts as
# a failure. Logs are kept in <build dir>/sanitize-logs/. Exit status 0 when every executable passed.
set -euo pipefail

mode="${1:-all}"
[ "$#" -gt 0 ] && shift
requested=("$@")
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${CMGP_JOBS:-2}"
# shellcheck source=scripts/sanitizer-trees.sh
source "$repo/scripts/sanitizer-trees.sh"

run_asan() {
  local build="$asan_build" tests
  if [ "${#requested[@]}" -gt 0 ]; then
    tests=("${requested[@]}")
  else
    mapfile -t tests < <(find "$repo/tests" -name '*Test.cpp' -printf '%f\n' | sed 's/\.cpp$//' |
                         grep -v -e '^HtmlViewerBrowserTest$' -e '^PackageTest$' | sort)
  fi
  configure_asan_tree
  if [ "${#requested[@]}" -gt 0 ]; then
    # The CLI tests run the (instrumented) cmgp executable; build it only when one of them runs.
    local targets=("${tests[@]}") t
    for t in "${tests[@]}"; do
      if [ -e "$repo/tests/cli/$t.cpp" ]; then targets+=(cmgp); break; fi
    done
    cmake --build "$build" --target "${targets[@]}" -j"$jobs"
  else
    # Everything at once: CMake's Makefiles build several --target goals one after another
    # (.NOTPARALLEL), which leaves a core idle for every single-file test executable.
    cmake --build "$build" -j"$jobs"
  fi
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$repo/scripts/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  local logs="$build/sanitize-logs"
  mkdir -p "$logs"
  # Two shards per executable keep both cores busy to the end: the longest executable
  # (PlanBuilderTest, 10 plans per reference problem) would otherwise run alone for minutes.
  # The longest runs are left to the Release suite, which runs them in full; under ASan + UBSan at
  # -Og they take minutes each and exercise no code the shorter tests do not: ContactModeTree
  # (instance /1 of the planner tests) relocating on every expansion; the reference problems scaled
  # ten times up; the path simplifier run to completion on every reference problem and the
  # determinism test's iteration-limited processes (ContactModePathSimplifierTest's worked examples
  # and the CLI tests cover both under the sanitizers); the command-line tests that plan every
  # problem or the big worlds to completion in several processes (two threads per plan, the big
  # worlds, parallel and sharded bench runs); and FCL's agreement with the exact separating-axis
  # test over 50,000 random poses (the detector's table fixtures run under the sanitizers).
  export GTEST_FILTER='-Planners/ContactModePlannerTest.*/1:ReferenceProblems/ScaledReferenceProblem.*_large:ReferenceProblems/SimplifiedReferenceProblem.*:ReferenceProblems/DeterminismTest.*:PlanThreads.TwoThreadsAreDeterministicWithAnIterationLimit:LargeProblems.EachIsSolvedWithAValidPlanWithinAnIterationCap:BenchCommand.JobsRunInParallelAndWriteTheSerialRuns:BenchCommand.ShardsPartitionTheRunMatrixAndTogetherMakeTheUnshardedRuns:ContactDetector.FclOverlapAgreesWithExactSatNearContact'
  export build logs GTEST_TOTAL_SHARDS=2
  for t in "${tests[@]}"; do printf '%s %s\n' "$t" 0 "$t" 1; done | xargs -P "$jobs" -n 2 bash -c \
    'if GTEST_SHARD_INDEX=$2 "$build/tests/$1" >"$logs/$1.$2.log" 2>&1; then echo "PASS $1 shard $2"
     else echo "FAIL $1 shard $2 ($logs/$1.$2.log)"; fi' _ |
    tee "$logs/summary.txt"
  local passed failed
  passed=$(grep -c '^PASS' "$logs/summary.txt" || true)
  failed=$(grep -c '^FAIL' "$logs/summary.txt" || true)
  echo "asan+ubsan: $passed shards passed, $failed failed"
  [ "$failed" -eq 0 ]
}

run_tsan() {
  local build="$tsan_build"
  configure_tsan_tree
  cmake --build "$build" --target ConcurrencyTest -j"$jobs"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$repo/scripts/tsan.supp"
  # TSan needs a non-randomised address space on kernels with large mmap randomisation.
  setarch "$(uname -m)" -R "$build/tests/ConcurrencyTest"
}

case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  *) echo "usage: scripts/sanitize.sh [asan|tsan|all] [TEST...]" >&2; exit 1 ;;
esac
