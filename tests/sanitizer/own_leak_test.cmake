# cmake -DPROGRAM=<own_leak> -P own_leak_test.cmake
# Run by CTest with the sanitizer build's environment (sanitizer_environment.cmake):
# the deliberate leak is reported, naming the function that leaked, and the
# process fails with LeakSanitizer's exit code (23); the same program without
# the leak passes and reports nothing.
execute_process(COMMAND ${PROGRAM} --leak RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
foreach(expected "ERROR: LeakSanitizer: detected memory leaks" "Direct leak of [0-9]+ byte" "make_image"
                 "own_leak.cpp" "SUMMARY: AddressSanitizer: [0-9]+ byte\\(s\\) leaked")
  if(NOT err MATCHES "${expected}")
    message(FATAL_ERROR "the deliberate leak was not reported (no /${expected}/; exit ${rc}):\n${err}")
  endif()
endforeach()
if(NOT rc EQUAL 23)
  message(FATAL_ERROR "the deliberate leak was reported but the process exited ${rc}, not 23:\n${err}")
endif()

execute_process(COMMAND ${PROGRAM} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR err MATCHES "LeakSanitizer")
  message(FATAL_ERROR "the program without the leak failed (exit ${rc}):\n${err}")
endif()
message(STATUS "the deliberate leak in gooch's code was caught (exit 23); without it the program passes")
