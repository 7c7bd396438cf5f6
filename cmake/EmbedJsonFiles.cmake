# motbench_embed_json_files(TARGET ROOT dir GLOBS pattern... HEADER h FUNCTION f): compiles the
# JSON files matching the patterns below dir into TARGET, as the span returned by f() (declared
# in h), so that commands work from a build without the source tree.
function(motbench_embed_json_files target)
  cmake_parse_arguments(E "" "ROOT;HEADER;FUNCTION" "GLOBS" ${ARGN})
  set(inputs "")
  foreach(g ${E_GLOBS})
    file(GLOB found CONFIGURE_DEPENDS ${E_ROOT}/${g})
    list(APPEND inputs ${found})
  endforeach()
  string(REPLACE ";" "|" globs "${E_GLOBS}")
  set(script ${PROJECT_SOURCE_DIR}/cmake/embed_json_files.cmake)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${E_FUNCTION}.cpp)
  # The list of files, rewritten only when it changes: a removed file re-embeds too (the
  # CONFIGURE_DEPENDS glob re-runs the configure step, which rewrites this list).
  set(list_file ${CMAKE_CURRENT_BINARY_DIR}/generated/${E_FUNCTION}.files)
  string(REPLACE ";" "\n" listed "${inputs}")
  file(CONFIGURE OUTPUT ${list_file} CONTENT "${listed}\n" @ONLY)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DROOT=${E_ROOT} -DOUT=${out} "-DGLOBS=${globs}"
            -DHEADER=${E_HEADER} -DFUNCTION=${E_FUNCTION} -P ${script}
    DEPENDS ${inputs} ${script} ${list_file}
    COMMENT "Embedding ${E_FUNCTION}" VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
