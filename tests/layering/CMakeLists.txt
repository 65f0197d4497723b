# The layering (cmake/GoochLayers.cmake), checked where a link graph cannot
# see, and shown to fail where it should.
set(root ${PROJECT_SOURCE_DIR})

# Every #include line of every layer against the layer table of this configure.
add_test(NAME layering.includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${root} -DTABLE=${PROJECT_BINARY_DIR}/gooch_layers.txt
                 -P ${root}/cmake/check_layer_includes.cmake)
set_tests_properties(layering.includes PROPERTIES LABELS unit)

# The include scan on a made-up tree: a GL-free layer that includes GL, and
# compare including the case status it avoids.
set(fixture ${CMAKE_CURRENT_SOURCE_DIR}/include_violation)
add_test(NAME layering.includes-detects-a-violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${fixture} -DTABLE=${fixture}/layers.txt
                 -P ${root}/cmake/check_layer_includes.cmake)
set_tests_properties(layering.includes-detects-a-violation PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "GL-free but includes <GL/glcorearb.h>.*may not include \"harness/gl/gl.h\".*may not include \"harness/core/status.h\" \\(it avoids that header\\)")

# The link check on a made-up project: its configure must stop.
add_test(NAME layering.links-detects-a-violation
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/link_violation
                 -B ${CMAKE_CURRENT_BINARY_DIR}/link_violation)
set_tests_properties(layering.links-detects-a-violation PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "gooch_compare must be free of GL but links gooch_gl: gooch_compare -> gooch_gl")

# The comparison library built and tested alone: no GL, no OpenImageIO, GL and
# OpenImageIO headers poisoned (compare_alone/CMakeLists.txt).
set(alone_options -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DGOOCH_WERROR=${GOOCH_WERROR}
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND alone_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME layering.compare-alone
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/compare_alone
                 ${CMAKE_CURRENT_BINARY_DIR}/compare_alone --build-generator ${CMAKE_GENERATOR}
                 --build-options ${alone_options}
                 --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
math(EXPR timeout "600 * ${GOOCH_TEST_TIME_FACTOR}")
set_tests_properties(layering.compare-alone PROPERTIES LABELS unit TIMEOUT ${timeout}
  ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")

# No GL object without an owner (harness/gl/gl_object.h): no glGen*/glCreate*
# outside the owners, and the check fails on a made-up raw glGenTextures.
add_test(NAME gl.owners COMMAND ${CMAKE_COMMAND} -DROOT=${root} -P ${root}/cmake/check_gl_owners.cmake)
set_tests_properties(gl.owners PROPERTIES LABELS unit)
add_test(NAME gl.owners-detects-a-raw-object
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/raw_gl_object -P ${root}/cmake/check_gl_owners.cmake)
set_tests_properties(gl.owners-detects-a-raw-object PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "harness/render/raw.cpp: creates a GL object without an owner .*glGenTextures\\(1, &texture\\)")
