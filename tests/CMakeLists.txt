# One GoogleTest executable per test folder holding .cpp files: tests/core/geometry ->
# test_core_geometry, tests/trackers -> test_trackers. A suite grows by adding a file, and
# each executable links only the library part it tests (see motbench_test_links below).
include(GoogleTest)
file(GLOB_RECURSE all_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# tests/programs holds programs the tests run (not test suites).
add_executable(motbench-test-external-tracker programs/external_tracker.cpp)
target_link_libraries(motbench-test-external-tracker PRIVATE motbench::trackers motbench_warnings)
set(test_dirs "")
foreach(src ${all_test_sources})
  # Not suites: tests/programs (programs the tests run) and tests/downstream (a project of its
  # own, built against the installed package by ci/install-check).
  file(RELATIVE_PATH rel_src ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  if(rel_src MATCHES "^(programs|downstream)/")
    continue()
  endif()
  # tests/mpi runs motbench under mpirun: only when motbench is built for MPI jobs.
  if(rel_src MATCHES "^mpi/" AND NOT MOTBENCH_WITH_MPI)
    continue()
  endif()
  get_filename_component(d ${src} DIRECTORY)
  list(APPEND test_dirs ${d})
endforeach()
list(REMOVE_DUPLICATES test_dirs)
foreach(dir ${test_dirs})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
  string(REPLACE "/" "_" suite ${rel})
  file(GLOB suite_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_executable(test_${suite} ${suite_sources})
  # tests/core/eval links motbench::core_eval; tests/trackers links motbench::trackers; ...
  if(TARGET motbench::${suite})
    set(lib motbench::${suite})
  else()
    set(lib motbench::results)
  endif()
  target_link_libraries(test_${suite} PRIVATE ${lib} motbench::core_io GTest::gtest GTest::gtest_main motbench_warnings)
  target_include_directories(test_${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${suite} PRIVATE
    MOTBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MOTBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}"
    MOTBENCH_EXTERNAL_TRACKER="$<TARGET_FILE:motbench-test-external-tracker>")
  add_dependencies(test_${suite} motbench-test-external-tracker)
  if(suite STREQUAL "mpi")
    target_compile_definitions(test_${suite} PRIVATE MOTBENCH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  gtest_discover_tests(test_${suite} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${suite}."
    PROPERTIES ENVIRONMENT "MOTBENCH_EXE=$<TARGET_FILE:motbench>")
endforeach()
