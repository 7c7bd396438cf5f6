# `cmake --install BUILD [--prefix P]`: the `motbench` executable (and `motbench-bench` beside it,
# which `motbench bench` runs) in bin/, the libraries in lib/, their public headers in
# include/motbench/ (cmake/MotbenchLibrary.cmake) and the CMake package in
# lib/cmake/motbench/: motbenchConfig.cmake, motbenchConfigVersion.cmake, motbenchTargets.cmake.
# Presets, parameter sets and spaces are compiled into the libraries, so the installed binary
# needs no data files.
include(CMakePackageConfigHelpers)

install(TARGETS motbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT motbench_runtime)
if(TARGET motbench-bench)
  install(TARGETS motbench-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          COMPONENT motbench_runtime)
endif()

set(MOTBENCH_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/motbench)
install(EXPORT motbenchTargets NAMESPACE motbench:: DESTINATION ${MOTBENCH_PACKAGE_DIR}
        COMPONENT motbench_development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/motbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/motbenchConfig.cmake INSTALL_DESTINATION ${MOTBENCH_PACKAGE_DIR})
# Before 1.0 a minor version may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/motbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/motbenchConfig.cmake
              ${PROJECT_BINARY_DIR}/motbenchConfigVersion.cmake
        DESTINATION ${MOTBENCH_PACKAGE_DIR} COMPONENT motbench_development)
