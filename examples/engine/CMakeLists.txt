# An engine's view: shadowfit::core found as an installed package, nothing from the testbed.
#   cmake -S examples/engine -B build/example -DCMAKE_PREFIX_PATH=/where/shadowfit/is/installed
cmake_minimum_required(VERSION 3.25)
project(shadowfit_engine_example LANGUAGES CXX)

find_package(shadowfit 0.4 REQUIRED)

add_executable(engine_example main.cpp lamp_truth.cpp)
target_link_libraries(engine_example PRIVATE shadowfit::core)  # brings glm and libepoxy
# Where the example's shaders are, and the installed library GLSL they #include.
target_compile_definitions(engine_example PRIVATE EXAMPLE_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders"
                                                  SHADOWFIT_GLSL_DIR="${shadowfit_GLSL_DIR}")
