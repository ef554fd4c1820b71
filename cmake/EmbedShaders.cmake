# Embeds every file under shaders/ into the binary as a C++ table, so the executable runs from any
# directory. The table is regenerated whenever a shader file changes.
function(shadowfit_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET_SOURCE;SHADER_DIR" "" ${ARGN})
  file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS RELATIVE ${ARG_SHADER_DIR}
       ${ARG_SHADER_DIR}/*.glsl ${ARG_SHADER_DIR}/*.vert ${ARG_SHADER_DIR}/*.frag ${ARG_SHADER_DIR}/*.comp)
  list(SORT shader_files)
  set(abs_files "")
  foreach(f IN LISTS shader_files)
    list(APPEND abs_files ${ARG_SHADER_DIR}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${ARG_TARGET_SOURCE}
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${ARG_SHADER_DIR} -DOUTPUT=${ARG_TARGET_SOURCE}
            "-DFILES=${shader_files}" -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_shaders_script.cmake
    DEPENDS ${abs_files} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_shaders_script.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
endfunction()
