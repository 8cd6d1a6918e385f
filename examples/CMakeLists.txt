# Example programs against the public API; each builds in CI.
file(GLOB CMGP_EXAMPLE_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(example_file IN LISTS CMGP_EXAMPLE_FILES)
  get_filename_component(example_name "${example_file}" NAME_WE)
  add_executable(example_${example_name} "${example_file}")
  target_link_libraries(example_${example_name} PRIVATE cmgp::ompl cmgp_warnings)
endforeach()
