# Sourced by scripts/sanitize.sh and scripts/fuzz.sh (after they set `repo`): the sanitizer build
# trees, configured in one place.
#   ASan + UBSan tree (CMGP_ASAN_BUILD_DIR, default <repo>/build-asan): GCC, the unit tests and the
#     cmgp executable.
#   Fuzz tree (CMGP_FUZZ_BUILD_DIR, default <repo>/build-fuzz): clang (libFuzzer needs it), ASan +
#     UBSan, only the core library and the two fuzz targets.
#   TSan tree (CMGP_TSAN_BUILD_DIR, default <repo>/build-tsan): GCC; only the targets a caller
#     builds (ConcurrencyTest).
# The unit tests stay with GCC: several assert what a fixed seed and iteration budget reach on the
# reference problems, which holds for the floating-point results of the README's GCC build; clang's
# differ in the last bits, and planning diverges from there.
# All are Debug builds (CMGP_ASSERT on) with line tables only (-g1: file and line in every report
# at half the compile time of full debug information), without benchmarks and examples, which no
# sanitizer job runs. The ASan + UBSan tree is -Og: GCC's UBSan instrumentation at -O1 took three
# times as long to compile (23 min against 7 for the tree on 2 cores), for tests that run 1.3 times
# faster. The other two are -O1. Compilers are given by full path: a tree first configured with
# another compiler is re-created.

asan_build="${CMGP_ASAN_BUILD_DIR:-$repo/build-asan}"
fuzz_build="${CMGP_FUZZ_BUILD_DIR:-$repo/build-fuzz}"
tsan_build="${CMGP_TSAN_BUILD_DIR:-$repo/build-tsan}"
sanitizer_common=(-DCMAKE_BUILD_TYPE=Debug -DCMGP_BUILD_BENCHMARKS=OFF -DCMGP_BUILD_EXAMPLES=OFF)

configure_asan_tree() {
  cmake -S "$repo" -B "$asan_build" "${sanitizer_common[@]}" "-DCMAKE_CXX_FLAGS_DEBUG=-Og -g1" \
    "-DCMAKE_CXX_COMPILER=$(command -v g++)" -DCMGP_BUILD_TESTS=ON -DCMGP_SANITIZE=address,undefined >/dev/null
}

configure_fuzz_tree() {
  cmake -S "$repo" -B "$fuzz_build" "${sanitizer_common[@]}" "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" \
    "-DCMAKE_CXX_COMPILER=$(command -v clang++)" -DCMGP_BUILD_TESTS=OFF -DCMGP_BUILD_FUZZERS=ON \
    -DCMGP_SANITIZE=address,undefined >/dev/null
}

configure_tsan_tree() {
  cmake -S "$repo" -B "$tsan_build" "${sanitizer_common[@]}" "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" \
    "-DCMAKE_CXX_COMPILER=$(command -v g++)" -DCMGP_BUILD_TESTS=ON -DCMGP_SANITIZE=thread >/dev/null
}
