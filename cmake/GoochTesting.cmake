# Test binaries. Each area is one GoogleTest binary; CTest runs it as
# `<area>.unit` (suites not named Gl*, label unit) and, for binaries built
# with GL, `<area>.gl` (suites named Gl*, label gl), one process each, so
# OpenImageIO's start-up and context creation are paid once per binary rather
# than once per test. Only entries that select tests are registered; the
# CTest test tests.entries checks that each one selects at least one test
# case, and that no suite of a unit entry is a GL one. An entry whose tests
# all skipped exits 77 and shows as skipped (tests/support/run_outcome.h).
#
#   gooch_add_test_binary(<area> SOURCES ... [LIBS ...] [GL] [NO_GL] [NO_OIIO])
#     GL: the binary has Gl* suites; links the GL test support (a shared
#         context per backend, tests/support/gl_test.h).
#     NO_GL / NO_OIIO: the binary may link nothing of GL / OpenImageIO
#         (checked over its link graph by gooch_check_layers).
find_package(GTest REQUIRED)

# How much longer a test may take in this build than its stated bound: the
# sanitizer build (-O0, ASan + UBSan) runs gooch's code several times slower.
# Scales the CTest timeouts that tests set and, through
# GOOCH_TEST_TIME_FACTOR, the time bounds inside tests (tests/support/sanitizer.h).
if(GOOCH_SANITIZE)
  set(GOOCH_TEST_TIME_FACTOR 4)
else()
  set(GOOCH_TEST_TIME_FACTOR 1)
endif()

if(NOT TARGET gooch_test_main)
  # main() of every test binary: GL-free and OpenImageIO-free.
  add_library(gooch_test_main STATIC ${GOOCH_ROOT}/tests/support/test_main.cpp)
  gooch_target_defaults(gooch_test_main)
  target_link_libraries(gooch_test_main PUBLIC GTest::gtest)
  target_compile_definitions(gooch_test_main PRIVATE GOOCH_BINARY_DIR="${PROJECT_BINARY_DIR}"
                             PUBLIC GOOCH_TEST_TIME_FACTOR=${GOOCH_TEST_TIME_FACTOR})
endif()

define_property(GLOBAL PROPERTY GOOCH_TEST_ENTRIES BRIEF_DOCS "binary|filter|kind of each CTest entry"
  FULL_DOCS "gooch_add_test_binary")

function(gooch_add_test_binary area)
  cmake_parse_arguments(T "GL;NO_GL;NO_OIIO" "" "SOURCES;LIBS" ${ARGN})
  if(T_GL AND T_NO_GL)
    message(FATAL_ERROR "gooch_add_test_binary(${area}): GL and NO_GL together")
  endif()
  set(target ${area}_tests)
  add_executable(${target} ${T_SOURCES})
  gooch_target_defaults(${target})
  target_link_libraries(${target} PRIVATE gooch_test_main ${T_LIBS})
  if(T_GL)
    target_link_libraries(${target} PRIVATE gooch_test_gl)
  endif()
  set(forbid "")
  if(T_NO_GL)
    list(APPEND forbid GL)
  endif()
  if(T_NO_OIIO)
    list(APPEND forbid OIIO)
  endif()
  if(forbid)
    gooch_forbid(${target} ${forbid})
  endif()
  # GOOCH_STRICT_UNIFORMS: setting an inactive uniform fails (render/program.h).
  set(env "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache" "GOOCH_SOURCE_DIR=${GOOCH_ROOT}"
      "GOOCH_STRICT_UNIFORMS=1")
  add_test(NAME ${area}.unit COMMAND ${target} --gtest_filter=-Gl*)
  set_tests_properties(${area}.unit PROPERTIES LABELS unit ENVIRONMENT "${env}" SKIP_RETURN_CODE 77)
  set_property(GLOBAL APPEND PROPERTY GOOCH_TEST_ENTRIES "$<TARGET_FILE:${target}>|-Gl*|unit|${area}.unit")
  if(T_GL)
    add_test(NAME ${area}.gl COMMAND ${target} --gtest_filter=Gl*)
    set_tests_properties(${area}.gl PROPERTIES LABELS gl ENVIRONMENT "${env}" SKIP_RETURN_CODE 77)
    set_property(GLOBAL APPEND PROPERTY GOOCH_TEST_ENTRIES "$<TARGET_FILE:${target}>|Gl*|gl|${area}.gl")
  endif()
endfunction()
