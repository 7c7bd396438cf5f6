# A project outside motbench's tree built against its installed CMake package, as a user's
# project would be (ci/install-check configures it with CMAKE_PREFIX_PATH = the install prefix).
cmake_minimum_required(VERSION 3.25)
project(motbench_downstream LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# 0.1 also checks motbenchConfigVersion.cmake (same major.minor).
find_package(motbench 0.1 CONFIG REQUIRED)

add_executable(track_and_evaluate track_and_evaluate.cpp)
target_link_libraries(track_and_evaluate PRIVATE motbench::results)
target_compile_options(track_and_evaluate PRIVATE -Wall -Wextra -Wpedantic -Werror)
