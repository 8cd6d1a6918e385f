# API documentation of the public headers (include/cmgp/) with Doxygen, from docs/Doxyfile.in.
#
#   cmake --build build --target docs      writes build/docs/html/index.html (needs doxygen)
#
# With the tests enabled, ctest's ApiDocs.NoDoxygenWarnings runs the same configuration with
# WARN_AS_ERROR = FAIL_ON_WARNINGS (output in build/docs/check/) and fails on any warning: an
# undocumented class, function or member, or a function without its @param or @return. Without
# doxygen (scripts/install-deps.sh installs it) the test is reported as skipped.
find_package(Doxygen QUIET)

set(CMGP_DOXYFILE "${PROJECT_BINARY_DIR}/docs/Doxyfile")
configure_file("${PROJECT_SOURCE_DIR}/docs/Doxyfile.in" "${CMGP_DOXYFILE}" @ONLY)

if(DOXYGEN_FOUND)
  add_custom_target(docs
    COMMAND "${DOXYGEN_EXECUTABLE}" "${CMGP_DOXYFILE}"
    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}/docs"
    COMMENT "Doxygen: API documentation in ${PROJECT_BINARY_DIR}/docs/html"
    VERBATIM)
endif()

if(CMGP_BUILD_TESTS)
  if(DOXYGEN_FOUND)
    set(CMGP_DOXYFILE_CHECK "${PROJECT_BINARY_DIR}/docs/Doxyfile.check")
    file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/docs/check")
    file(WRITE "${CMGP_DOXYFILE_CHECK}"
      "@INCLUDE = ${CMGP_DOXYFILE}\nOUTPUT_DIRECTORY = ${PROJECT_BINARY_DIR}/docs/check\nWARN_AS_ERROR = FAIL_ON_WARNINGS\n")
    add_test(NAME ApiDocs.NoDoxygenWarnings COMMAND "${DOXYGEN_EXECUTABLE}" "${CMGP_DOXYFILE_CHECK}"
      WORKING_DIRECTORY "${PROJECT_BINARY_DIR}/docs")
    # Doxygen exits non-zero on a warning; the expression also catches a version that only prints.
    set_tests_properties(ApiDocs.NoDoxygenWarnings PROPERTIES FAIL_REGULAR_EXPRESSION "(warning|error):" TIMEOUT 300)
  else()
    add_test(NAME ApiDocs.NoDoxygenWarnings
      COMMAND "${CMAKE_COMMAND}" -E echo "doxygen not found: the API documentation check is skipped")
    set_tests_properties(ApiDocs.NoDoxygenWarnings PROPERTIES SKIP_REGULAR_EXPRESSION "doxygen not found")
  endif()
endif()
