# The sanitizer build (GOOCH_SANITIZE, the debug preset): the environment
# every test runs in, and the proof that a leak of gooch's own still fails.
if(NOT GOOCH_SANITIZE)
  return()
endif()

set(GOOCH_LSAN_SUPPRESSIONS ${CMAKE_CURRENT_SOURCE_DIR}/lsan-suppressions.txt)
configure_file(sanitizer_environment.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_environment.cmake @ONLY)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_environment.cmake)

add_executable(sanitizer_own_leak own_leak.cpp)
gooch_target_defaults(sanitizer_own_leak)
target_link_libraries(sanitizer_own_leak PRIVATE gooch_image)
add_test(NAME sanitizer.own-leak-is-caught
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sanitizer_own_leak>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/own_leak_test.cmake)
set_tests_properties(sanitizer.own-leak-is-caught PROPERTIES LABELS unit)
