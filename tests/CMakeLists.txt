find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(shadowfit_tests
  test_main.cpp)
target_link_libraries(shadowfit_tests PRIVATE shadowfit_cli_lib GTest::gtest_main)
target_include_directories(shadowfit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
gtest_discover_tests(shadowfit_tests)
