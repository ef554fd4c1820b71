find_package(GTest REQUIRED)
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
  skeleton_test.cpp
  scene_test.cpp
  box_shadow_test.cpp
  render_determinism_test.cpp
  cli_test.cpp
  reference_test.cpp
  compare_test.cpp
  light_fitter_test.cpp
  partition_test.cpp
  filter_test.cpp
  grid_phase_test.cpp
  point_light_test.cpp
  bench_test.cpp)
pkg_check_modules(WEBP_DEMUX REQUIRED IMPORTED_TARGET libwebpdemux)  # reads back the report's animations
target_link_libraries(shadowfit_tests PRIVATE shadowfit_cli_lib shadowfit_gltf_builder GTest::gtest_main PkgConfig::GLFW PkgConfig::STB
                                              PkgConfig::WEBP_DEMUX nlohmann_json::nlohmann_json)
target_include_directories(shadowfit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(shadowfit_tests PRIVATE SHADOWFIT_EXECUTABLE="$<TARGET_FILE:shadowfit_cli>"
                                                  SHADOWFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(shadowfit_tests PRIVATE ${SHADOWFIT_WARNINGS})
add_dependencies(shadowfit_tests shadowfit_cli)
# Each test runs in its own process (its own GL context), so ctest -j spreads them over the cores.
gtest_discover_tests(shadowfit_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 240)
