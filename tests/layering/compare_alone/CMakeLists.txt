# The comparison library alone: images in memory and compare, with their
# tests, in a project that looks for neither GL nor OpenImageIO and whose
# include path puts poisoned GL, EGL, KHR and OpenImageIO headers first (each
# one an #error). It builds and its tests pass only if compare needs none of
# them. Built and run by the CTest test layering.compare-alone.
cmake_minimum_required(VERSION 3.25)
project(gooch_compare_alone LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
list(APPEND CMAKE_MODULE_PATH ${root}/cmake)
include(GoochWarnings)
include(GoochLayers)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
target_include_directories(gooch_flags BEFORE INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/poison)

add_subdirectory(${root}/harness/core core)
add_subdirectory(${root}/harness/image image)
add_subdirectory(${root}/harness/compare compare)

enable_testing()
include(GoochTesting)
add_subdirectory(${root}/tests/harness/compare compare_tests)
gooch_check_layers()
