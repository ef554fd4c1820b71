# Embeds GLSL files into the binary as a C++ table, so programs run from any directory. The table
# is regenerated whenever one of the files changes.
#   shadowfit_embed_shaders(TARGET_SOURCE out.cpp FUNCTION name ENTRIES embedded/name.glsl /abs/path ...)
# defines `std::span<const EmbeddedShader> shadowfit::gl::name()` (src/gl/embedded_shaders.hpp);
# each file is found under its embedded name by the shader library's #include.
function(shadowfit_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET_SOURCE;FUNCTION" "ENTRIES" ${ARGN})
  set(names "")
  set(paths "")
  set(entries ${ARG_ENTRIES})
  while(entries)
    list(POP_FRONT entries name path)
    list(APPEND names ${name})
    list(APPEND paths ${path})
  endwhile()
  add_custom_command(
    OUTPUT ${ARG_TARGET_SOURCE}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_TARGET_SOURCE} -DFUNCTION=${ARG_FUNCTION}
            "-DNAMES=${names}" "-DPATHS=${paths}" -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_shaders_script.cmake
    DEPENDS ${paths} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/embed_shaders_script.cmake
    COMMENT "Embedding shaders (${ARG_FUNCTION})"
    VERBATIM)
endfunction()

# ENTRIES for every shader file under `dir` (optionally only under `dir`/`subdir`), named by their
# path relative to `dir`; appended to the list variable `out`.
function(shadowfit_shader_entries out dir)
  cmake_parse_arguments(ARG "" "ONLY;EXCEPT" "" ${ARGN})
  set(root ${dir})
  if(ARG_ONLY)
    set(root ${dir}/${ARG_ONLY})
  endif()
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${dir}
       ${root}/*.glsl ${root}/*.vert ${root}/*.tesc ${root}/*.tese ${root}/*.frag ${root}/*.comp)
  list(SORT files)
  set(entries ${${out}})
  foreach(f IN LISTS files)
    if(ARG_EXCEPT AND f MATCHES "^${ARG_EXCEPT}/")
      continue()
    endif()
    list(APPEND entries ${f} ${dir}/${f})
  endforeach()
  set(${out} ${entries} PARENT_SCOPE)
endfunction()
