# libFuzzer targets (scripts/fuzz.sh): built with clang when CMGP_BUILD_FUZZERS is ON. The cmgp
# library gets coverage instrumentation (-fsanitize=fuzzer-no-link); combine with
# CMGP_SANITIZE=address,undefined so that memory errors and undefined behaviour are crashes.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CMGP_BUILD_FUZZERS needs clang (libFuzzer); configure with CXX=clang++")
endif()

target_compile_options(cmgp_core PRIVATE -fsanitize=fuzzer-no-link)

foreach(fuzzer ProblemLoaderFuzzer PlanReaderFuzzer)
  add_executable(${fuzzer} "${fuzzer}.cpp")
  target_link_libraries(${fuzzer} PRIVATE cmgp::core cmgp_warnings)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${fuzzer} PRIVATE CMGP_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/examples/problems")
  set_target_properties(${fuzzer} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
endforeach()
