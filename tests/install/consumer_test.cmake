# cmake -DBUILD_DIR=... -DSOURCE=... -DWORK=... -DOPTIONS=a|b -P consumer_test.cmake
# Installs gooch's build into WORK/prefix, builds the consumer project against
# that prefix, and runs its test: Matching.* must pass; Differing.* must
# fail, print the metrics and FLIP, and write the actual, reference, diff,
# mask and FLIP map.
string(REPLACE "|" ";" OPTIONS "${OPTIONS}")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/images)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
foreach(f bin/gooch lib/libgooch_oiio.so lib/libgooch_compare.a lib/cmake/gooch/goochConfig.cmake
          include/gooch/harness/testing/image_expectations.h include/gooch/harness/compare/image_compare.h)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()

# Against the prefix only: the build tree is not on any search path.
run("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${WORK}/prefix
    ${OPTIONS})
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)

set(ENV{CONSUMER_WORK} ${WORK})
set(ENV{GOOCH_TEST_IMAGE_DIR} ${WORK}/images)
set(ENV{GOOCH_OIIO_MODULE} ${WORK}/prefix/lib/libgooch_oiio.so)
execute_process(COMMAND ${WORK}/build/consumer_test --gtest_filter=Matching.* RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\\[  PASSED  \\] 4 tests")
  message(FATAL_ERROR "the matching tests did not all pass (${rc}):\n${out}\n${err}")
endif()

execute_process(COMMAND ${WORK}/build/consumer_test --gtest_filter=Differing.* RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the differing test passed:\n${out}")
endif()
set(stem ${WORK}/images/Differing.OnePixelShiftFailsWithoutShiftRadius-1)
foreach(expected "does not match .*reference.png" "max \\|d\\| +0\\.70[0-9]* at \\(8, 6\\) in R"
                 "24 pixels \\(3.125%\\) still differ after the shift test \\(radius 0\\)" "verdict +FAIL"
                 "FLIP +mean 0\\.[0-9]+, p25" "diff: ${stem}.diff.png" "flip: ${stem}.flip.png")
  if(NOT out MATCHES "${expected}")
    message(FATAL_ERROR "the failure message lacks /${expected}/:\n${out}")
  endif()
endforeach()
foreach(role actual reference diff mask flip)
  if(NOT EXISTS ${stem}.${role}.png)
    message(FATAL_ERROR "the failing test did not write ${stem}.${role}.png:\n${out}")
  endif()
endforeach()

# The installed command runs from its prefix, PNG and (through the installed
# module, found beside bin/) EXR.
unset(ENV{GOOCH_OIIO_MODULE})
run("installed gooch compare" ${WORK}/prefix/bin/gooch compare ${WORK}/reference.png ${WORK}/actual.png)
run("installed gooch compare, EXR" ${WORK}/prefix/bin/gooch compare ${WORK}/reference.png ${WORK}/frame.exr
    --threshold 0)
message(STATUS "install.consumer: installed, built against the prefix; matching tests pass, the differing one fails "
               "with its metrics and images")
