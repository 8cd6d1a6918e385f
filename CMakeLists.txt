cmake_minimum_required(VERSION 3.22)
project(cmgp VERSION 0.1.0 DESCRIPTION "Contact-mode guided quasistatic manipulation planning in 2D" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CMGP_BUILD_TESTS "Build the unit tests" ${PROJECT_IS_TOP_LEVEL})
option(CMGP_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(CMGP_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ${PROJECT_IS_TOP_LEVEL})
option(CMGP_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
set(CMGP_SANITIZE "" CACHE STRING "Sanitizers for every cmgp target, e.g. address,undefined or thread (empty: none)")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(cmgpDependencies)
# Before the targets: their $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> needs the variable.
include(GNUInstallDirs)

# Warnings for cmgp's own code only; linked PRIVATE so consumers never inherit them.
add_library(cmgp_warnings INTERFACE)
target_compile_options(cmgp_warnings INTERFACE -Wall -Wextra -Wpedantic)
# Sanitizer builds (scripts/sanitize.sh, scripts/fuzz.sh): every target that links cmgp_warnings.
if(CMGP_SANITIZE)
  target_compile_options(cmgp_warnings INTERFACE -fsanitize=${CMGP_SANITIZE} -fno-omit-frame-pointer)
  target_link_options(cmgp_warnings INTERFACE -fsanitize=${CMGP_SANITIZE})
endif()

# ---- cmgp::core: geometry, contacts, modes, QP, mechanics, I/O, rendering. No OMPL. ----
file(GLOB_RECURSE CMGP_CORE_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*.cpp")
list(FILTER CMGP_CORE_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(cmgp_core ${CMGP_CORE_SOURCES})
add_library(cmgp::core ALIAS cmgp_core)
set_target_properties(cmgp_core PROPERTIES EXPORT_NAME core OUTPUT_NAME cmgp_core POSITION_INDEPENDENT_CODE ON)
target_compile_features(cmgp_core PUBLIC cxx_std_17)
target_include_directories(cmgp_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(cmgp_core
  PUBLIC Eigen3::Eigen
  PRIVATE fcl yaml-cpp nlohmann_json::nlohmann_json Boost::headers cmgp_warnings)

# ---- cmgp::ompl: state spaces, control space, propagator, planners. ----
file(GLOB CMGP_OMPL_SOURCES CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/spaces/*.cpp" "${PROJECT_SOURCE_DIR}/planners/*.cpp")
add_library(cmgp_ompl ${CMGP_OMPL_SOURCES})
add_library(cmgp::ompl ALIAS cmgp_ompl)
set_target_properties(cmgp_ompl PROPERTIES EXPORT_NAME ompl OUTPUT_NAME cmgp_ompl POSITION_INDEPENDENT_CODE ON)
target_include_directories(cmgp_ompl PRIVATE "${PROJECT_SOURCE_DIR}/planners" "${PROJECT_SOURCE_DIR}/spaces")
target_link_libraries(cmgp_ompl PUBLIC cmgp::core ompl::ompl PRIVATE cmgp_warnings)

# ---- the cmgp executable, left at the top of the build tree (build/cmgp) ----
file(GLOB CMGP_CLI_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/cli/*.cpp")
add_executable(cmgp ${CMGP_CLI_SOURCES})
set_target_properties(cmgp PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
target_link_libraries(cmgp PRIVATE cmgp::ompl nlohmann_json::nlohmann_json yaml-cpp cmgp_warnings)
# Where an installed `cmgp bench` finds the reference problems, relative to its own directory.
file(RELATIVE_PATH CMGP_PROBLEMS_FROM_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/cmgp/problems")
target_compile_definitions(cmgp PRIVATE CMGP_VERSION="${PROJECT_VERSION}"
  CMGP_PROBLEMS_FROM_BINDIR="${CMGP_PROBLEMS_FROM_BINDIR}")

if(CMGP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CMGP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(CMGP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CMGP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(cmgpInstall)
# The `docs` target (Doxygen) and the ApiDocs.NoDoxygenWarnings test.
include(cmgpDocs)
