# Example programs against the public API; each builds in CI.
file(GLOB CMGP_EXAMPLE_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(example_file IN LISTS CMGP_EXAMPLE_FILES)
  get_filename_component(example_name "${example_file}" NAME_WE)
  add_executable(example_${example_name} "${example_file}")
  target_link_libraries(example_${example_name} PRIVATE cmgp::ompl cmgp_warnings)
endforeach()

# MinimalPlan is the smallest complete program of the README's "Using cmgp from C++" section, shown
# there verbatim: Readme.CppExampleIsMinimalPlan keeps the two identical, Examples.MinimalPlan runs
# it on problem 01 (exit 0: solved) and Examples.MinimalPlanPassesCheck verifies its plan with
# `cmgp check`. tests/package builds it against the installed package; tests/cli/ExamplesTest.cpp
# runs the other examples.
if(CMGP_BUILD_TESTS)
  set(minimal_problem "${PROJECT_SOURCE_DIR}/examples/problems/01_move_and_pivot_block.yaml")
  set(minimal_plan "${CMAKE_CURRENT_BINARY_DIR}/MinimalPlan.plan.json")
  add_test(NAME Readme.CppExampleIsMinimalPlan
    COMMAND "${CMAKE_COMMAND}" "-DREADME=${PROJECT_SOURCE_DIR}/README.md"
            "-DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/MinimalPlan.cpp"
            -P "${PROJECT_SOURCE_DIR}/cmake/CheckReadmeExample.cmake")
  add_test(NAME Examples.MinimalPlan COMMAND example_MinimalPlan "${minimal_problem}" "${minimal_plan}")
  set_tests_properties(Examples.MinimalPlan PROPERTIES FIXTURES_SETUP cmgp_minimal_plan TIMEOUT 120)
  add_test(NAME Examples.MinimalPlanPassesCheck COMMAND cmgp check "${minimal_problem}" "${minimal_plan}")
  set_tests_properties(Examples.MinimalPlanPassesCheck PROPERTIES FIXTURES_REQUIRED cmgp_minimal_plan)
endif()
