# A project consuming an installed cmgp, as a user's would: built by PackageTest against the
# install tree of the current build (cmake -DCMAKE_PREFIX_PATH=<prefix>).
cmake_minimum_required(VERSION 3.22)
project(cmgp_package_consumer LANGUAGES CXX)

find_package(cmgp 0.1 REQUIRED)

# The planner layer: cmgp::ompl brings cmgp::core, OMPL and everything they link.
add_executable(plan_consumer main.cpp)
target_link_libraries(plan_consumer PRIVATE cmgp::ompl)

# The README's smallest complete program, built exactly as the README tells a user to build it.
add_executable(readme_example "${CMAKE_CURRENT_SOURCE_DIR}/../../examples/MinimalPlan.cpp")
target_link_libraries(readme_example PRIVATE cmgp::ompl)

# The OMPL-free core alone.
add_executable(core_consumer core_main.cpp)
target_link_libraries(core_consumer PRIVATE cmgp::core)
