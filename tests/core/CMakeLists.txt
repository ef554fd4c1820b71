# The core library's own tests: public headers and a GL context only (no testbed), so they also
# run in a -DSHADOWFIT_BUILD_TESTBED=OFF build where GoogleTest is installed.
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  message(STATUS "shadowfit: GoogleTest not found, the core tests are not built")
  return()
endif()
include(GoogleTest)
# The headless EGL context the testbed uses; an engine brings its own.
add_executable(shadowfit_core_tests core_test.cpp engine_api_test.cpp engine_state_test.cpp contract_test.cpp shadow_atlas_test.cpp technique_entry_test.cpp core_support.cpp contract_support.cpp gl_program.cpp
  ${PROJECT_SOURCE_DIR}/src/gl/gl_context_egl.cpp ${PROJECT_SOURCE_DIR}/src/gl/gl_debug.cpp ${PROJECT_SOURCE_DIR}/src/util/log.cpp)
target_include_directories(shadowfit_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(shadowfit_core_tests PRIVATE shadowfit::core GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_options(shadowfit_core_tests PRIVATE ${SHADOWFIT_WARNINGS})
gtest_discover_tests(shadowfit_core_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120)
