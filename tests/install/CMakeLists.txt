# The installed package, used from outside: cmake --install into a fresh
# prefix, which is then moved; a small project (consumer/) configured
# against the moved prefix only, built, and its GoogleTest run with the build
# tree hidden: the matching half must pass, EXR through the prefix's module
# included, the differing half must fail with the metrics and the images
# (consumer_test.cmake). Its work folder lies outside the build tree, which
# is hidden while the consumer runs.
set(consumer_options -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
string(REPLACE ";" "|" consumer_options "${consumer_options}")
# One work folder per build tree: several build trees on a machine run this at once.
string(MD5 build_id "${PROJECT_BINARY_DIR}")
string(SUBSTRING ${build_id} 0 12 build_id)
set(consumer_work /tmp/gooch-install-consumer-${build_id})
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${consumer_work} "-DOPTIONS=${consumer_options}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
math(EXPR timeout "600 * ${GOOCH_TEST_TIME_FACTOR}")
set_tests_properties(install.consumer PROPERTIES LABELS unit TIMEOUT ${timeout} ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")
