cmake_minimum_required(VERSION 3.25)
project(shadowfit VERSION 0.4.0 DESCRIPTION "View-adaptive shadow mapping (Bhandare 2012) and a testbed" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(SHADOWFIT_BUILD_TESTBED "Build the testbed (scenes, Embree truth, reports, CLI, viewer) on top of the core" ON)
option(SHADOWFIT_BUILD_TESTS "Build the GoogleTest suite (needs the testbed)" ON)
option(SHADOWFIT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SHADOWFIT_FUZZ "Build only the loaders' libFuzzer targets: glTF, scene JSON, OBJ cages (needs clang++)" OFF)

# Every dependency is a Debian package (see scripts/debian-packages.txt); nothing is vendored.
# The core library needs only glm and an OpenGL loader (libepoxy).
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

set(SHADOWFIT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                       -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
# `make test` (and so CI) builds with it: a new warning fails there, not in a user's build with
# another compiler.
option(SHADOWFIT_WERROR "Treat the project's warnings as errors" OFF)
if(SHADOWFIT_WERROR)
  list(APPEND SHADOWFIT_WARNINGS -Werror)
endif()

if(SHADOWFIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/EmbedShaders.cmake)

# ---- shadowfit::core: the fit (thesis Ch. 3-4) for an engine's own OpenGL 4.5 renderer ----------
# Public headers in include/shadowfit/, private sources in src/shadow/ (and the shader library in
# src/gl/), its GLSL in shaders/shadowfit/ (embedded, and installed for an engine's own #include).
set(SHADOWFIT_CORE_GLSL_ENTRIES shadowfit/gpu_contract.h ${CMAKE_CURRENT_SOURCE_DIR}/include/shadowfit/gpu_contract.h)
shadowfit_shader_entries(SHADOWFIT_CORE_GLSL_ENTRIES ${CMAKE_CURRENT_SOURCE_DIR}/shaders ONLY shadowfit)
shadowfit_embed_shaders(TARGET_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/core_shaders.cpp FUNCTION coreShaders
                        ENTRIES ${SHADOWFIT_CORE_GLSL_ENTRIES})
add_library(shadowfit_core STATIC
  src/version.cpp
  src/gl/shader_library.cpp
  src/gl/depth_framebuffer.cpp
  src/gl/fenced_readback.cpp
  src/shadow/light_fit.cpp
  src/shadow/light_crop.cpp
  src/shadow/light_fit_settings.cpp
  src/shadow/light_fitter.cpp
  src/shadow/light_fitter_probe.cpp
  src/shadow/light_block.cpp
  src/shadow/view_reduction.cpp
  src/shadow/keep_test.cpp
  src/shadow/caster_grid.cpp
  src/shadow/evsm_moments.cpp
  src/shadow/fit_pass.cpp
  src/shadow/shadow_map_set.cpp
  src/shadow/layer_readback.cpp
  src/shadow/coarse_skip.cpp
  src/shadow/depth_samplers.cpp
  src/shadow/glsl_defines.cpp
  src/shadow/engine_source.cpp
  src/shadow/binding_checks.cpp
  src/shadow/gl_binding_guard.cpp
  src/shadow/names.cpp
  src/shadow/technique_entry.cpp
  src/shadow/partitions.cpp
  src/shadow/lispsm.cpp
  src/shadow/shadow_filter.cpp
  src/lamps/lamp_layout.cpp
  src/lamps/lamp_shadows.cpp
  src/lamps/lamp_fit_atlas.cpp
  src/lamps/lamp_reduction.cpp
  src/lamps/lamp_allocation.cpp
  src/lamps/lamp_slot_cache.cpp
  src/lamps/lamp_coarse.cpp
  src/lamps/shadow_atlas.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/core_shaders.cpp)
add_library(shadowfit::core ALIAS shadowfit_core)
set_target_properties(shadowfit_core PROPERTIES OUTPUT_NAME shadowfit EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(shadowfit_core
  PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shadowfit_core PUBLIC glm::glm PkgConfig::EPOXY)
target_compile_definitions(shadowfit_core PRIVATE SHADOWFIT_VERSION_STRING="${PROJECT_VERSION}")
target_compile_options(shadowfit_core PRIVATE ${SHADOWFIT_WARNINGS})
target_compile_features(shadowfit_core PUBLIC cxx_std_20)
include(cmake/InstallCore.cmake)
if(SHADOWFIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/core)
endif()

if(NOT SHADOWFIT_BUILD_TESTBED)
  return()
endif()

# ---- The testbed on top: scenes and assets, renderer, Embree truth, reports, CLI, viewer ---------
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebpmux libwebp)  # the report's animated error maps
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # Debian's libimgui.a includes the GLFW and OpenGL 3 backends
find_package(CLI11 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)  # only for its header: src/asset/tinygltf_impl.cpp compiles the parser
get_target_property(TINYGLTF_INCLUDE_DIR TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)
find_package(tinyobjloader CONFIG REQUIRED)  # the same: src/asset/tinyobj_impl.cpp compiles it
get_target_property(TINYOBJ_INCLUDE_DIR tinyobjloader::tinyobjloader INTERFACE_INCLUDE_DIRECTORIES)

set(SHADOWFIT_TESTBED_GLSL_ENTRIES "")
shadowfit_shader_entries(SHADOWFIT_TESTBED_GLSL_ENTRIES ${CMAKE_CURRENT_SOURCE_DIR}/shaders EXCEPT shadowfit)
shadowfit_embed_shaders(TARGET_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/testbed_shaders.cpp FUNCTION testbedShaders
                        ENTRIES ${SHADOWFIT_TESTBED_GLSL_ENTRIES})

# Asset loading and the scene model: no OpenGL, so the fuzzer (fuzz/) builds them alone.
set(SHADOWFIT_ASSET_SOURCES
  src/util/log.cpp
  src/util/atomic_file.cpp
  src/scene/shapes.cpp
  src/scene/skeleton.cpp
  src/scene/camera_path.cpp
  src/scene/scene.cpp
  src/scene/scene_lights.cpp
  src/asset/tinygltf_impl.cpp
  src/asset/gltf_document.cpp
  src/asset/gltf_accessor.cpp
  src/asset/gltf_animation.cpp
  src/asset/gltf_import.cpp
  src/asset/scene_file.cpp
  src/asset/tinyobj_impl.cpp
  src/asset/obj_import.cpp
  src/subdiv/quad_cage.cpp
  src/subdiv/acc_patches.cpp)
set_source_files_properties(src/asset/tinygltf_impl.cpp src/asset/tinyobj_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
set(SHADOWFIT_TINYGLTF_DEFINITIONS TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE)

if(SHADOWFIT_FUZZ)
  # The loaders alone (no OpenGL), instrumented for coverage, ASan and UBSan; tinygltf included:
  # the glTF loader and the scene JSON loader, over the same sources.
  foreach(fuzzer gltf_loader scene_file obj_loader)
    add_executable(fuzz_${fuzzer} fuzz/${fuzzer}_fuzzer.cpp ${SHADOWFIT_ASSET_SOURCES})
    target_include_directories(fuzz_${fuzzer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                       ${TINYGLTF_INCLUDE_DIR} ${TINYOBJ_INCLUDE_DIR})
    target_link_libraries(fuzz_${fuzzer} PRIVATE glm::glm PkgConfig::STB nlohmann_json::nlohmann_json)
    target_compile_definitions(fuzz_${fuzzer} PRIVATE ${SHADOWFIT_TINYGLTF_DEFINITIONS})
    target_compile_options(fuzz_${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
    target_link_options(fuzz_${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  return()
endif()

# The testbed library: everything the CLI, the viewer and the tests share, on the core.
add_library(shadowfit_testbed STATIC
  ${SHADOWFIT_ASSET_SOURCES}
  src/asset/gltf_export.cpp
  src/gl/gl_context_egl.cpp
  src/gl/gl_debug.cpp
  src/scene/default_scene.cpp
  src/scene/atrium_scene.cpp
  src/scene/builtin_scenes.cpp
  src/scene/walker_character.cpp
  src/scene/serpent_character.cpp
  src/scene/smooth_scene.cpp
  src/render/camera.cpp
  src/render/caster_pass.cpp
  src/render/caster_culling.cpp
  src/render/scene_gpu.cpp
  src/render/smooth_patches_gpu.cpp
  src/render/tessellation.cpp
  src/render/lamp_casters.cpp
  src/reference/lamp_metrics.cpp
  src/render/lamp_metrics_pass.cpp
  src/render/renderer.cpp
  src/render/metrics_pass.cpp
  src/render/pass_timers.cpp
  src/render/testbed_shaders.cpp
  src/reference/cutout_mask.cpp
  src/reference/cutout_region.cpp
  src/reference/light_disc_samples.cpp
  src/reference/ray_scene.cpp
  src/reference/shadow_metrics.cpp
  src/reference/soft_shadow_metrics.cpp
  src/report/png_writer.cpp
  src/report/drawing.cpp
  src/report/metric_images.cpp
  src/report/metrics_json.cpp
  src/report/html_report.cpp
  src/report/compare_table.cpp
  src/report/lamp_report.cpp
  src/report/suite_report.cpp
  src/report/frame_report.cpp
  src/report/svg_plot.cpp
  src/report/webp_animation.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/testbed_shaders.cpp)
target_include_directories(shadowfit_testbed PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src PRIVATE ${TINYGLTF_INCLUDE_DIR} ${TINYOBJ_INCLUDE_DIR})
target_link_libraries(shadowfit_testbed PUBLIC shadowfit_core PRIVATE PkgConfig::STB PkgConfig::WEBP nlohmann_json::nlohmann_json
                                                                        embree Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(shadowfit_testbed PRIVATE ${SHADOWFIT_TINYGLTF_DEFINITIONS} $<$<CONFIG:Debug>:SHADOWFIT_GL_DEBUG=1>)
target_compile_options(shadowfit_testbed PRIVATE ${SHADOWFIT_WARNINGS})

# The interactive viewer: GLFW window + Dear ImGui over the testbed renderer.
add_library(shadowfit_view STATIC
  src/view/camera_controller.cpp
  src/view/input_script.cpp
  src/view/viewer.cpp
  src/view/viewer_panel.cpp
  src/view/viewer_window.cpp)
target_include_directories(shadowfit_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shadowfit_view PUBLIC shadowfit_testbed PRIVATE PkgConfig::GLFW PkgConfig::IMGUI embree)
target_compile_options(shadowfit_view PRIVATE ${SHADOWFIT_WARNINGS})

# The testbed's command-line front end; a thin layer over the library.
add_library(shadowfit_cli_lib STATIC
  src/cli/cli_main.cpp
  src/cli/help_format.cpp
  src/cli/cli_common.cpp
  src/cli/interrupt.cpp
  src/cli/memory_budget.cpp
  src/cli/cli_info.cpp
  src/cli/cli_render.cpp
  src/cli/cli_compare.cpp
  src/cli/compare_lamps.cpp
  src/cli/results_folder.cpp
  src/cli/settings_file.cpp
  src/cli/compare_suite.cpp
  src/cli/cli_bench.cpp
  src/cli/cli_export.cpp
  src/cli/cli_view.cpp
  src/cli/technique_list.cpp
  src/cli/option_use.cpp)
target_include_directories(shadowfit_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(shadowfit_cli_lib PUBLIC shadowfit_testbed shadowfit_view CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(shadowfit_cli_lib PRIVATE ${SHADOWFIT_WARNINGS})

add_executable(shadowfit_cli src/cli/main.cpp)
set_target_properties(shadowfit_cli PROPERTIES OUTPUT_NAME shadowfit)
target_link_libraries(shadowfit_cli PRIVATE shadowfit_cli_lib)
target_compile_options(shadowfit_cli PRIVATE ${SHADOWFIT_WARNINGS})

if(SHADOWFIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
