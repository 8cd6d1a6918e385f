find_package(GTest REQUIRED)
include(GoogleTest)

# Test support: one fixed-seed main for tests that touch OMPL (ompl::RNG must be seeded before
# any RNG exists), plus shared helpers.
add_library(cmgp_test_support STATIC support/TestUtilities.cpp)
target_include_directories(cmgp_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(cmgp_test_support PUBLIC cmgp::core GTest::gtest)
target_compile_definitions(cmgp_test_support PUBLIC
  CMGP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  CMGP_PROBLEMS_DIR="${PROJECT_SOURCE_DIR}/examples/problems"
  CMGP_EXECUTABLE="$<TARGET_FILE:cmgp>")

add_library(cmgp_ompl_test_main STATIC support/OmplTestMain.cpp)
target_link_libraries(cmgp_ompl_test_main PUBLIC cmgp::ompl GTest::gtest)

# cmgp_add_test(<Name> SOURCES <files> [OMPL]): one executable per test file, discovered by ctest.
function(cmgp_add_test name)
  cmake_parse_arguments(ARG "OMPL" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE cmgp_test_support cmgp_warnings)
  if(ARG_OMPL)
    target_link_libraries(${name} PRIVATE cmgp_ompl_test_main)
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# Every tests/<module>/<Name>Test.cpp is a test; spaces/, planners/ and cli/ need OMPL.
file(GLOB_RECURSE CMGP_TEST_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp")
foreach(test_file IN LISTS CMGP_TEST_FILES)
  get_filename_component(test_name "${test_file}" NAME_WE)
  file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}" "${test_file}")
  if(rel MATCHES "^(spaces|planners|cli)/")
    cmgp_add_test(${test_name} SOURCES "${test_file}" OMPL)
    if(rel MATCHES "^cli/")
      add_dependencies(${test_name} cmgp)
    endif()
  else()
    cmgp_add_test(${test_name} SOURCES "${test_file}")
  endif()
endforeach()

# The layering of docs/contributing.md: no include goes up a layer (scripts/check-layering.py), and
# the check itself finds both kinds of offence in its fixture tree (tests/layering/).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Layering.NoIncludeGoesUpALayer
         COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-layering.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME Layering.TheCheckFindsIncludesThatGoUp
         COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-layering.py"
                 "${CMAKE_CURRENT_SOURCE_DIR}/layering")
set_tests_properties(Layering.TheCheckFindsIncludesThatGoUp PROPERTIES PASS_REGULAR_EXPRESSION
  "UpwardInclude.h:2: geometry includes cmgp/mechanics/ModeQp.h, a higher layer(.|\n)*OmplInclude.cpp:2: the core \\(qp\\) includes OMPL")

# The repository documents itself: every file, section, rule or heading a file cites is in it, and no
# file cites a path outside it (scripts/check-doc-references.py); the check itself finds each kind of
# offence in its fixture tree (tests/doc-references/), and nothing in the two lines it cites correctly.
# The expected lines are escaped so that this file does not cite them.
add_test(NAME DocReferences.EveryCitedDocumentIsInTheRepository
         COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-doc-references.py" "${PROJECT_SOURCE_DIR}")
add_test(NAME DocReferences.TheCheckFindsMissingDocuments
         COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-doc-references.py"
                 "${CMAKE_CURRENT_SOURCE_DIR}/doc-references")
set_tests_properties(DocReferences.TheCheckFindsMissingDocuments PROPERTIES PASS_REGULAR_EXPRESSION
  "^src[/]Cites[.]cpp:3: docs[/]mechanics[.]md has no section 7[.]3\nsrc[/]Cites[.]cpp:4: cites docs[/]cli[.]md, which is not in the repository\nsrc[/]Cites[.]cpp:5: cites [.][.][/][.][.][/][.][.][/]docs[/]contributing[.]md, outside the repository\nsrc[/]Cites[.]cpp:6: cites docs[/]figures, which is not in the repository\nsrc[/]Cites[.]cpp:7: docs[/]mechanics[.]md has no rule 2\nsrc[/]Cites[.]cpp:7: docs[/]mechanics[.]md has no table row E2\nsrc[/]Cites[.]cpp:8: docs[/]mechanics[.]md has no heading #parameters\nsrc[/]Cites[.]cpp:8: docs[/]mechanics[.]md has no heading \"Limits\"")
