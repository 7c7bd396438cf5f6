configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/version.hpp @ONLY)
# core is one library made of one part per sub-folder, so that each part builds (and is
# tested) on its own: core/geometry -> motbench::core_geometry, and so on.
motbench_library(core_io DIR io nlohmann_json::nlohmann_json fmt::fmt)
motbench_library(core_geometry DIR geometry Eigen3::Eigen)
motbench_library(core_data DIR data motbench::core_geometry motbench::core_io Eigen3::Eigen
  INTERNAL_HEADERS frame_order.hpp)
motbench_library(core_filters DIR filters motbench::core_geometry Eigen3::Eigen)
motbench_library(core_assign DIR assign Eigen3::Eigen)
motbench_library(core_eval DIR eval motbench::core_data motbench::core_assign TBB::tbb)
motbench_library(core_sim DIR sim motbench::core_data INTERNAL_HEADERS embedded_sensor_files.hpp)
# The sensor presets are compiled in (core/sim/embedded_sensor_files.hpp).
motbench_embed_json_files(motbench_core_sim ROOT ${CMAKE_CURRENT_SOURCE_DIR}/sim/sensors
  GLOBS *.json HEADER core/sim/embedded_sensor_files.hpp FUNCTION embedded_sensor_files)
# The catalogue of datasets by name (kitti, vod, synthetic, a folder) and their profiles: above
# data, sim and eval (a profile names its evaluations).
motbench_library(core_datasets DIR datasets motbench::core_data motbench::core_sim
  motbench::core_eval)
add_library(motbench_core INTERFACE)
target_link_libraries(motbench_core INTERFACE motbench::core_io motbench::core_geometry
  motbench::core_data motbench::core_filters motbench::core_assign motbench::core_eval
  motbench::core_sim motbench::core_datasets)
add_library(motbench::core ALIAS motbench_core)
motbench_install_library(motbench_core core)
install(FILES ${PROJECT_BINARY_DIR}/generated/core/version.hpp
        DESTINATION ${MOTBENCH_INSTALL_INCLUDEDIR}/core COMPONENT motbench_development)
