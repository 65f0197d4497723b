# A made-up tree that breaks the layering: a GL-free layer linking GL. Its
# configure must fail with the check's message (CTest test
# layering.links-detects-a-violation).
cmake_minimum_required(VERSION 3.25)
project(gooch_link_violation NONE)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../../cmake/GoochLayers.cmake)
add_library(OpenGL::EGL INTERFACE IMPORTED)
add_library(gooch_gl INTERFACE)
target_link_libraries(gooch_gl INTERFACE OpenGL::EGL)
add_library(gooch_image INTERFACE)
add_library(gooch_compare INTERFACE)
target_link_libraries(gooch_compare INTERFACE gooch_image gooch_gl)
gooch_layer(image harness/image GL_FREE)
gooch_layer(gl harness/gl)
gooch_layer(compare harness/compare GL_FREE USES image)
gooch_check_layers()
