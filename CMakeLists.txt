cmake_minimum_required(VERSION 3.25)
project(gooch VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Headless renders of the Gooch et al. SIGGRAPH 98 NPR lighting models, diffed against references")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GOOCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GOOCH_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(GOOCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GOOCH_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(GOOCH_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GoochWarnings)
include(GoochEmbed)

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)   # libEGL (glvnd); GL itself is loaded per context
find_package(glm REQUIRED)
# pkg-config rather than find_package: Debian 12's OpenImageIO CMake config
# names /usr/include/opencv4, which exists only with libopencv-dev installed.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(spng REQUIRED IMPORTED_TARGET spng)   # PNG without OpenImageIO (harness/image_io/png_codec.h)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(assimp REQUIRED)
pkg_check_modules(tomlplusplus REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)

include(GoochLayers)

# The layers, bottom up, one folder and one library each; a layer may use
# only the layers it names under USES (and what those use). GL_FREE layers
# never see GL or EGL, OIIO_FREE ones never OpenImageIO: checked over the
# link graph when this file is configured and over every #include line by the
# CTest test layering.includes (cmake/GoochLayers.cmake). AVOIDS names
# headers of a used layer that a layer still may not include.
#          layer     folder            restrictions        may use
gooch_layer(core     harness/core      GL_FREE OIIO_FREE)  # errors and exit codes, case status, files, threads
gooch_layer(image    harness/image     GL_FREE OIIO_FREE)  # images in memory, no I/O
gooch_layer(compare  harness/compare   GL_FREE OIIO_FREE  USES image core  # metrics, the pass rule, FLIP; its own verdict,
            AVOIDS harness/core/error.h harness/core/status.h)         # never the runner's status or exit codes
gooch_layer(image_io harness/image_io  GL_FREE            USES image core)  # image files: PNG (libspng), the rest through OpenImageIO as a module
gooch_layer(lighting lighting          GL_FREE OIIO_FREE  USES core)        # the paper's models, CPU twins of the GLSL
gooch_layer(models   models            GL_FREE OIIO_FREE  USES core)        # meshes, import, edges
gooch_layer(scene    harness/scene     GL_FREE OIIO_FREE  USES models lighting core)  # camera, target and colour formats
gooch_layer(gl       harness/gl                           USES core)        # contexts and entry points
gooch_layer(render   harness/render                       USES gl scene image lighting models core)  # GL passes
gooch_layer(suite    harness/suite     GL_FREE OIIO_FREE  USES scene compare lighting models core)  # suite files
gooch_layer(truth    harness/truth     GL_FREE OIIO_FREE  USES scene image lighting models core)  # CPU ground truth
gooch_layer(report   harness/report    GL_FREE OIIO_FREE  USES compare core)  # JSON, JUnit, HTML, console
gooch_layer(accept   harness/accept    GL_FREE            USES suite report image_io)  # run manifests, bless --from
gooch_layer(runner   harness/runner                       USES suite report render truth image_io accept)  # check, bless, render
gooch_layer(review   harness/review    GL_FREE            USES accept)  # gooch review: the report served, accept buttons
gooch_layer(stress   harness/stress                       USES render)        # numerical stress
gooch_layer(bench    harness/bench                        USES runner)        # time against error
gooch_layer(cli      harness/cli       TARGET gooch       USES bench stress runner accept review)  # the gooch command
gooch_layer(testing  harness/testing   GL_FREE            USES compare image_io)  # GoogleTest expectations for other projects

get_property(gooch_layers GLOBAL PROPERTY GOOCH_LAYERS)
foreach(layer IN LISTS gooch_layers)
  get_property(folder GLOBAL PROPERTY GOOCH_LAYER_${layer}_FOLDER)
  add_subdirectory(${folder})
endforeach()

if(GOOCH_BUILD_FUZZERS)
  enable_testing()  # the fuzz smoke runs (label fuzz) are CTest tests
  add_subdirectory(fuzz)
endif()

if(GOOCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(GOOCH_BUILD_BENCHMARKS)
  add_subdirectory(microbench)
endif()

gooch_check_layers()

# cmake --install: the gooch command, the OpenImageIO module, and the
# comparison as a CMake package (find_package(gooch): gooch::compare,
# gooch::image_io, gooch::testing).
include(GoochInstall)
