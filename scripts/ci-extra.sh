#!/usr/bin/env bash
# The reliability jobs .ci/run adds after the README's build and tests (issue 7), sized so that the
# whole of .ci/run stays under 30 minutes on 2 cores:
#   1. asan   the unit tests under ASan + UBSan (scripts/sanitize.sh asan)
#   2. fuzz   both libFuzzer targets, FUZZ_SECONDS each (scripts/fuzz.sh; clang, only the core
#             library and the fuzzers)
#   3. tsan   ConcurrencyTest under ThreadSanitizer (scripts/sanitize.sh tsan; builds only it)
#   4. soak   SOAK_RUNS planning runs, each re-checked by `cmgp check`, with the README build's
#             executable (scripts/soak.sh; CMGP, default <repo>/build/cmgp)
#   scripts/ci-extra.sh
# Environment: FUZZ_SECONDS (default 30), SOAK_RUNS (default 50), and those of the scripts above.
# Every job runs even when an earlier one failed; a summary gives each job's status and wall time.
# Exit status 0 when all passed.
set -uo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fuzz_seconds="${FUZZ_SECONDS:-30}"
soak_runs="${SOAK_RUNS:-50}"
export CMGP="${CMGP:-$repo/build/cmgp}"
export SOAK_JOBS="${SOAK_JOBS:-2}"

# CPU seconds (user + system) of this shell's finished children: with the wall time it tells a slow
# job from a machine shared with other work.
children_cpu() {
  awk -v tick="$(getconf CLK_TCK)" '{ printf "%d", ($16 + $17) / tick }' "/proc/$$/stat"
}

summary=()
failed=0
# job NAME COMMAND...: runs the command, records its status, wall time and CPU time.
job() {
  local name="$1" start=$SECONDS cpu status=0
  shift
  cpu=$(children_cpu)
  echo "== ci-extra: $name"
  "$@" || status=$?
  summary+=("$(printf '%-5s %-4s wall %5d s  cpu %5d s' "$name" "$([ "$status" -eq 0 ] && echo ok || echo FAIL)" \
    $((SECONDS - start)) $(($(children_cpu) - cpu)))")
  [ "$status" -eq 0 ] || failed=1
}

job asan "$repo/scripts/sanitize.sh" asan
job fuzz "$repo/scripts/fuzz.sh" "$fuzz_seconds"
job tsan "$repo/scripts/sanitize.sh" tsan
job soak "$repo/scripts/soak.sh" "$soak_runs"

echo "== ci-extra summary (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
printf '%s\n' "${summary[@]}"
exit "$failed"
