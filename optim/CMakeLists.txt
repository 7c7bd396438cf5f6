# Internal: the embedded pipeline catalogues (reached through pipeline_space.hpp) and the
# study's own optimiser plumbing (reached through study.hpp by algorithm name).
motbench_library(optim motbench::trackers NLopt::nlopt_cxx TBB::tbb INTERNAL_HEADERS
  default_pipeline_space.hpp search_algorithm.hpp sobol_sequence.hpp)

# The default parameter spaces are compiled in (optim/default_space.hpp).
motbench_embed_json_files(motbench_optim ROOT ${CMAKE_CURRENT_SOURCE_DIR}/spaces
  GLOBS *.json */*.json HEADER optim/default_space.hpp FUNCTION embedded_space_files)

# The pipeline search's component catalogues, one per parameter set (optim/pipeline_space.hpp).
motbench_embed_json_files(motbench_optim ROOT ${CMAKE_CURRENT_SOURCE_DIR}/pipelines
  GLOBS *.json HEADER optim/default_pipeline_space.hpp FUNCTION embedded_pipeline_space_files)

# MPI jobs: only optim/distributed/cluster_mpi.cpp includes mpi.h (cluster_single.cpp otherwise).
if(MOTBENCH_WITH_MPI)
  target_link_libraries(motbench_optim PRIVATE MPI::MPI_CXX)
  target_compile_definitions(motbench_optim PRIVATE MOTBENCH_WITH_MPI)
endif()
