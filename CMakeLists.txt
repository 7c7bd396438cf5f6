cmake_minimum_required(VERSION 3.25)
project(motbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MOTBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOTBENCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MOTBENCH_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(MOTBENCH_FUZZ "Build the libFuzzer targets (clang only)" OFF)
set(MOTBENCH_FUZZ_COVERAGE_IGNORELIST "" CACHE STRING
    "With MOTBENCH_FUZZ: a SanitizerCoverage ignorelist (path in the source tree); empty = none")

# ccache, when installed, makes rebuilds in several build folders cheap (ci/setup installs it).
find_program(MOTBENCH_CCACHE ccache)
if(MOTBENCH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${MOTBENCH_CCACHE}")
endif()

# Every dependency is a Debian package found by find_package; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(NLopt REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
# MPI jobs (optim/distributed/cluster.hpp): AUTO builds for them when an MPI is installed, ON
# requires one, OFF leaves it out (the sanitizer and fuzz presets: MPI's own code is not built
# with their instrumentation). Only MPI's C API is used, through the CXX component.
set(MOTBENCH_MPI AUTO CACHE STRING "Build for MPI jobs (mpirun, srun): AUTO, ON or OFF")
set_property(CACHE MOTBENCH_MPI PROPERTY STRINGS AUTO ON OFF)
set(MOTBENCH_WITH_MPI OFF)
if(NOT MOTBENCH_MPI STREQUAL "OFF")
  set(MPI_CXX_SKIP_MPICXX ON)
  if(MOTBENCH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  set(MOTBENCH_WITH_MPI ${MPI_CXX_FOUND})
endif()
message(STATUS "motbench: MPI jobs ${MOTBENCH_WITH_MPI}")
if(MOTBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MOTBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Warnings are errors on project code only (imported targets are SYSTEM includes).
add_library(motbench_warnings INTERFACE)
target_compile_options(motbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation at -O3
  # (GCC bug 105329); the warning stays on for other compilers.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(MOTBENCH_SANITIZE)
  target_compile_options(motbench_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(motbench_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Fuzzing (clang only): every project target gets ASan and UBSan and coverage instrumentation
# (all code but what MOTBENCH_FUZZ_COVERAGE_IGNORELIST names), and fuzz/ adds one libFuzzer
# executable per parser (see the README's paragraph on fuzzing and the `fuzz` preset).
if(MOTBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOTBENCH_FUZZ=ON needs clang++ (libFuzzer), found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  target_compile_options(motbench_warnings INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(motbench_warnings INTERFACE -fsanitize=address,undefined)
  # An ignorelist keeps the coverage callbacks out of code no fuzz target reaches (the sanitizer
  # preset: its test suites then run the simulation and evaluation without them).
  # The list's hash is in the flags, so that editing it rebuilds what it changes.
  if(MOTBENCH_FUZZ_COVERAGE_IGNORELIST)
    set(ignorelist ${PROJECT_SOURCE_DIR}/${MOTBENCH_FUZZ_COVERAGE_IGNORELIST})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ignorelist})
    file(SHA1 ${ignorelist} ignorelist_sha1)
    target_compile_options(motbench_warnings INTERFACE -fsanitize-coverage-ignorelist=${ignorelist}
      -DMOTBENCH_COVERAGE_IGNORELIST_SHA1=${ignorelist_sha1})
  endif()
endif()

# Installed headers keep their source-tree paths below include/motbench/
# (cmake/MotbenchLibrary.cmake).
include(GNUInstallDirs)
set(MOTBENCH_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/motbench)
include(cmake/MotbenchLibrary.cmake)
include(cmake/EmbedJsonFiles.cmake)

add_subdirectory(core)
add_subdirectory(trackers)
add_subdirectory(optim)
add_subdirectory(results)
add_subdirectory(cli)
if(MOTBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOTBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOTBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()

# cmake --install: executables, libraries, public headers and the CMake package.
include(cmake/MotbenchInstall.cmake)
