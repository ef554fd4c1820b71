find_package(GTest REQUIRED)
# OpenSubdiv (libosd-dev): the exact limit surface subdiv_test.cpp holds the patches to. Debian 12's
# OpenSubdivConfig.cmake names static libraries the package does not ship, so the shared library
# and the headers are found directly.
find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
include(GoogleTest)

# glTF files made in code: the tests' samples, the fuzzer's seed corpus, the load-time file.
add_library(shadowfit_gltf_builder STATIC gltf/gltf_builder.cpp gltf/gltf_samples.cpp)
target_include_directories(shadowfit_gltf_builder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadowfit_gltf_builder PUBLIC nlohmann_json::nlohmann_json PRIVATE shadowfit_testbed)
target_compile_options(shadowfit_gltf_builder PRIVATE ${SHADOWFIT_WARNINGS})
add_executable(shadowfit_gltf_samples gltf/gltf_samples_main.cpp)
target_link_libraries(shadowfit_gltf_samples PRIVATE shadowfit_gltf_builder)
target_compile_options(shadowfit_gltf_samples PRIVATE ${SHADOWFIT_WARNINGS})

add_executable(shadowfit_tests
  test_support.cpp
  gltf_test.cpp
  gltf_bad_files_test.cpp
  gltf_corpus_test.cpp
  view_test.cpp
  context_test.cpp
  shader_library_test.cpp
  light_fit_test.cpp
  lispsm_test.cpp
  skeleton_test.cpp
  scene_test.cpp
  scene_lights_test.cpp
  lamps_test.cpp
  shadow_atlas_test.cpp
  box_shadow_test.cpp
  render_determinism_test.cpp
  cli_test.cpp
  cutout_test.cpp
  atrium_test.cpp
  coarse_skip_test.cpp
  receiver_plane_test.cpp
  soft_shadow_test.cpp
  reference_test.cpp
  compare_test.cpp
  results_folder_test.cpp
  contract_test.cpp
  core/contract_support.cpp
  core/gl_program.cpp
  light_fitter_test.cpp
  partition_test.cpp
  filter_test.cpp
  grid_phase_test.cpp
  point_light_test.cpp
  subdiv_test.cpp
  smooth_test.cpp
  obj_test.cpp
  bench_test.cpp
  metrics_unchanged_test.cpp)
pkg_check_modules(WEBP_DEMUX REQUIRED IMPORTED_TARGET libwebpdemux)  # reads back the report's animations
target_link_libraries(shadowfit_tests PRIVATE shadowfit_cli_lib shadowfit_gltf_builder GTest::gtest_main PkgConfig::GLFW PkgConfig::STB
                                              PkgConfig::WEBP_DEMUX nlohmann_json::nlohmann_json ${OSD_CPU_LIBRARY})
target_include_directories(shadowfit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(shadowfit_tests SYSTEM PRIVATE ${OSD_INCLUDE_DIR})
target_compile_definitions(shadowfit_tests PRIVATE SHADOWFIT_EXECUTABLE="$<TARGET_FILE:shadowfit_cli>"
                                                  SHADOWFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(shadowfit_tests PRIVATE ${SHADOWFIT_WARNINGS})
add_dependencies(shadowfit_tests shadowfit_cli)
# Each test runs in its own process (its own GL context), so ctest -j spreads them over the cores.
gtest_discover_tests(shadowfit_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 240)
