# Tests mirror the source tree, one GoogleTest binary an area
# (cmake/GoochTesting.cmake: gooch_add_test_binary).
include(GoochTesting)

# The GL test support: one shared context per backend (tests/support/gl_test.h).
add_library(gooch_test_gl STATIC support/gl_test.cpp)
gooch_target_defaults(gooch_test_gl)
target_link_libraries(gooch_test_gl PUBLIC gooch_gl GTest::gtest)

# Each area that has a CMakeLists.txt is built.
foreach(area models lighting harness regression portability stress layering reliability install browser sanitizer ci)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# Every CTest entry of a test binary selects at least one test case, and no
# suite of a unit entry is a GL one (named Gl*, or instantiated as .../Gl*):
# an entry that runs nothing asserts nothing.
get_property(entries GLOBAL PROPERTY GOOCH_TEST_ENTRIES)
list(JOIN entries "\n" entries_text)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_entries.txt CONTENT "${entries_text}\n")
add_test(NAME tests.entries
         COMMAND ${CMAKE_COMMAND} -DENTRIES=${CMAKE_CURRENT_BINARY_DIR}/test_entries.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_entries.cmake)
set_tests_properties(tests.entries PROPERTIES LABELS unit)
# ... and the check fails where it should: an entry whose filter selects nothing.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_entries_empty.txt
     CONTENT "$<TARGET_FILE:compare_tests>|Gl*|gl|compare.gl (made up: selects nothing)\n")
add_test(NAME tests.entries-detects-an-empty-entry
         COMMAND ${CMAKE_COMMAND} -DENTRIES=${CMAKE_CURRENT_BINARY_DIR}/test_entries_empty.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_entries.cmake)
set_tests_properties(tests.entries-detects-an-empty-entry PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "compare.gl \\(made up: selects nothing\\) runs no test case")
# The test support itself: the shared main's rules (tests/support/run_outcome.h)
# as a function, and the main itself, run on a probe binary under filters
# that hit each rule (support.main).
gooch_add_test_binary(support NO_GL NO_OIIO SOURCES support/run_outcome_test.cpp)
add_executable(main_probe support/main_probe_test.cpp)
gooch_target_defaults(main_probe)
target_link_libraries(main_probe PRIVATE gooch_test_main)
add_test(NAME support.main COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:main_probe>
                                   -P ${CMAKE_CURRENT_SOURCE_DIR}/support/main_probe.cmake)
set_tests_properties(support.main PROPERTIES LABELS unit)
