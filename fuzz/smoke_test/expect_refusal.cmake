# cmake -DSMOKE=<smoke_run.sh> -DEXPECT=<regex> [-DFAKE=<mode>] -DARGS=a|b|... -P expect_refusal.cmake
# Runs smoke_run.sh with ARGS (FAKE: FAKE_FUZZER's mode for
# fake_fuzzer.sh) and passes only when it fails with a message matching
# EXPECT: the smoke run refuses to pass when it did not fuzz.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env FAKE_FUZZER=${FAKE} sh ${SMOKE} ${ARGS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(rc EQUAL 0)
  message(FATAL_ERROR "smoke_run.sh passed; it had to fail with /${EXPECT}/:\n${out}${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "smoke_run.sh failed (${rc}) without /${EXPECT}/:\n${out}${err}")
endif()
message(STATUS "refused as it must be: ${EXPECT}")
