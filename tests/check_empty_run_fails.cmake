# A run of a test binary whose filter selects nothing fails on its own, and
# says why (tests/support/test_main.cpp), whoever registered it. Run as a
# script, not as a CTest entry of the binary, so that no registered entry
# selects nothing (check_test_entries.cmake holds every entry to that).
#   cmake -DBINARY=<test binary> -P check_empty_run_fails.cmake
cmake_minimum_required(VERSION 3.25)
execute_process(COMMAND ${BINARY} --gtest_filter=NoSuchSuite.NoSuchCase
                ERROR_VARIABLE err OUTPUT_QUIET RESULT_VARIABLE rc TIMEOUT 60)
if(rc EQUAL 0)
  message(FATAL_ERROR "${BINARY} --gtest_filter=NoSuchSuite.NoSuchCase selected nothing and exited 0")
endif()
if(NOT err MATCHES "selects no test case; a run that tests nothing fails")
  message(FATAL_ERROR "${BINARY} exited ${rc} on an empty selection without saying why:\n${err}")
endif()
message(STATUS "${BINARY}: an empty selection exits ${rc}, saying why")
