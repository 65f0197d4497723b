# The installed package, used from outside: cmake --install into a fresh
# prefix, a small project (consumer/) configured against that prefix only,
# built, and its GoogleTest run: the matching half must pass, the differing
# half must fail with the metrics and the images (consumer_test.cmake).
set(consumer_options -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
string(REPLACE ";" "|" consumer_options "${consumer_options}")
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work "-DOPTIONS=${consumer_options}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS unit TIMEOUT 600 ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")
