# motbench_library(NAME [DIR dir] [INTERNAL_HEADERS h...] DEPS...): a static library built from
# every .cpp below DIR (default: the current folder), with the repository root as the include
# root ("core/geometry/box.hpp"). Sources are globbed so that adding a file to a folder needs no
# edit of a shared list. A folder without sources yet becomes an interface library.
#
# The library is installed and exported as motbench::NAME (cmake/MotbenchInstall.cmake), with
# every header below DIR except INTERNAL_HEADERS (paths relative to DIR): installed headers sit
# under include/motbench/ with the same paths as in the source tree, so that downstream code
# includes them exactly as motbench's own code does.
function(motbench_library name)
  cmake_parse_arguments(ARG "" "DIR" "INTERNAL_HEADERS" ${ARGN})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  if(ARG_DIR)
    set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DIR})
  endif()
  set(includes $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
               $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
               $<INSTALL_INTERFACE:${MOTBENCH_INSTALL_INCLUDEDIR}>)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(sources)
    add_library(motbench_${name} STATIC ${sources})
    target_include_directories(motbench_${name} PUBLIC ${includes})
    # Warnings are for building motbench, not for its users: not exported.
    target_link_libraries(motbench_${name} PUBLIC ${ARG_UNPARSED_ARGUMENTS}
                          PRIVATE $<BUILD_INTERFACE:motbench_warnings>)
  else()
    add_library(motbench_${name} INTERFACE)
    target_include_directories(motbench_${name} INTERFACE ${includes})
    target_link_libraries(motbench_${name} INTERFACE ${ARG_UNPARSED_ARGUMENTS})
  endif()
  add_library(motbench::${name} ALIAS motbench_${name})
  motbench_install_library(motbench_${name} ${name})
  motbench_install_headers(${dir} ${ARG_INTERNAL_HEADERS})
endfunction()

# Installs TARGET into the export set of the CMake package under the name motbench::NAME.
function(motbench_install_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT motbenchTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT motbench_development)
endfunction()

# Installs every .hpp below dir but the internal ones (relative to dir), keeping its path
# relative to the repository root.
function(motbench_install_headers dir)
  set(internal "")
  foreach(h ${ARGN})
    if(NOT EXISTS ${dir}/${h})
      message(FATAL_ERROR "INTERNAL_HEADERS: ${dir}/${h} does not exist")
    endif()
    list(APPEND internal ${dir}/${h})
  endforeach()
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${dir}/*.hpp)
  foreach(h ${headers})
    if(h IN_LIST internal)
      continue()
    endif()
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${h})
    get_filename_component(sub ${rel} DIRECTORY)
    install(FILES ${h} DESTINATION ${MOTBENCH_INSTALL_INCLUDEDIR}/${sub}
            COMPONENT motbench_development)
  endforeach()
endfunction()
