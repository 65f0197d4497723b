# cmake -DBUILD_DIR=... -DSOURCE=... -DWORK=... -DOPTIONS=a|b -P consumer_test.cmake
# The installed package stands alone:
#   1. cmake --install into WORK/prefix; no installed file names the build
#      tree (BUILD_DIR) or the source tree;
#   2. the prefix is moved to WORK/moved/prefix, and the consumer project is
#      configured against the moved prefix only, and built;
#   3. with the build tree hidden (an empty tmpfs mounted over it in a mount
#      namespace of the test's own), the consumer's test runs: Matching.*,
#      EXR through the prefix's module included, must pass; Differing.* must
#      fail, print the metrics and FLIP, and write the actual, reference,
#      diff, mask and FLIP map; the installed gooch compares PNG and EXR;
#   4. with the prefix's module renamed, the EXR test and gooch's EXR compare
#      must fail naming the module: nothing else supplied it.
# WORK must lie outside BUILD_DIR (it stays visible when the build tree is hidden).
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

# 1. No installed file names where gooch was built (file(STRINGS) reads the
# printable runs of binaries too).
get_filename_component(source_dir ${SOURCE}/../../.. ABSOLUTE)
file(GLOB_RECURSE installed ${WORK}/prefix/*)
set(named "")
foreach(f IN LISTS installed)
  foreach(tree ${BUILD_DIR} ${source_dir})
    string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" pattern "${tree}")
    file(STRINGS ${f} hits REGEX "${pattern}" LIMIT_COUNT 1)
    if(hits)
      list(APPEND named "${f} names ${tree}: ${hits}")
    endif()
  endforeach()
endforeach()
if(named)
  list(JOIN named "\n  " named)
  message(FATAL_ERROR "installed files name the build or source tree:\n  ${named}")
endif()

# 2. Moved, then configured and built against the moved prefix only.
file(MAKE_DIRECTORY ${WORK}/moved)
file(RENAME ${WORK}/prefix ${WORK}/moved/prefix)
set(prefix ${WORK}/moved/prefix)
run("configuring the consumer" ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${prefix} ${OPTIONS})
run("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/build)

# 3. The build tree out of reach: `unshare --mount` gives the commands a
# mount namespace of their own, where an empty tmpfs covers BUILD_DIR (the
# rest of the machine, and CTest's other tests, still see it).
set(hide unshare --mount -- sh -c "mount -t tmpfs -o size=1m gooch-hidden \"$0\" && exec \"$@\"" ${BUILD_DIR})
execute_process(COMMAND ${hide} test -e ${BUILD_DIR}/CMakeCache.txt RESULT_VARIABLE visible ERROR_VARIABLE err)
if(visible EQUAL 0 OR err)
  message(FATAL_ERROR "cannot hide the build tree ${BUILD_DIR} (unshare --mount and mount need root): ${err}")
endif()

set(ENV{CONSUMER_WORK} ${WORK})
set(ENV{GOOCH_TEST_IMAGE_DIR} ${WORK}/images)
unset(ENV{GOOCH_OIIO_MODULE})
execute_process(COMMAND ${hide} ${WORK}/build/consumer_test --gtest_filter=Matching.* RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\\[  PASSED  \\] 4 tests")
  message(FATAL_ERROR "the matching tests did not all pass with the build tree hidden (${rc}):\n${out}\n${err}")
endif()

execute_process(COMMAND ${hide} ${WORK}/build/consumer_test --gtest_filter=Differing.* RESULT_VARIABLE rc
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

# The installed command runs from the moved prefix, PNG and (through the
# module beside bin/../lib) EXR.
run("installed gooch compare" ${hide} ${prefix}/bin/gooch compare ${WORK}/reference.png ${WORK}/actual.png)
run("installed gooch compare, EXR" ${hide} ${prefix}/bin/gooch compare ${WORK}/reference.png ${WORK}/frame.exr
    --threshold 0)

# 4. The prefix's module gone: EXR must fail, naming the module, so that
# step 3's EXR passes were the prefix's module and nothing else.
file(RENAME ${prefix}/lib/libgooch_oiio.so ${prefix}/lib/libgooch_oiio.so.away)
execute_process(COMMAND ${hide} ${WORK}/build/consumer_test --gtest_filter=Matching.ExrThroughTheInstalledModule
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "cannot load the OpenImageIO module libgooch_oiio.so")
  message(FATAL_ERROR "the EXR test did not fail without the prefix's module (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${hide} ${prefix}/bin/gooch compare ${WORK}/reference.png ${WORK}/frame.exr
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "cannot load the OpenImageIO module libgooch_oiio.so")
  message(FATAL_ERROR "gooch compare of an EXR did not fail without the prefix's module (${rc}):\n${out}\n${err}")
endif()
file(RENAME ${prefix}/lib/libgooch_oiio.so.away ${prefix}/lib/libgooch_oiio.so)
file(REMOVE_RECURSE ${WORK})
message(STATUS "install.consumer: installed, moved, built against the moved prefix; with the build tree hidden the "
               "matching tests pass (EXR through the prefix's module), the differing one fails with its metrics "
               "and images; without the prefix's module EXR fails")
