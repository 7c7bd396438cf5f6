file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motbench ${cli_sources})
target_link_libraries(motbench PRIVATE motbench::results CLI11::CLI11 fmt::fmt motbench_warnings)

# The commit for `motbench --version`, asked of git at every build (cli/build_commit.hpp).
set(build_commit_source ${PROJECT_BINARY_DIR}/generated/cli/build_commit.cpp)
add_custom_target(motbench_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${build_commit_source}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_commit.cmake
  BYPRODUCTS ${build_commit_source} VERBATIM)
target_sources(motbench PRIVATE ${build_commit_source})
add_dependencies(motbench motbench_build_commit)
