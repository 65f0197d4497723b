# One entry of the portability matrix (tests/portability/CMakeLists.txt):
# proves which renderer ran from what the driver reports, then checks the
# suite on it.
#   cmake -DGOOCH=<gooch> -DSUITE=<folder> -DOUT=<folder> [-DENV=A=1|B=2] [-DARGS=--backend|osmesa]
#         -DEXPECT_RENDERER=<key's renderer field> [-DEXPECT_BITS=<n>] [-DEXPECT_GL=<major.minor>]
#         [-DEXPECT_MAX_SAMPLES=<n>] [-DEXPECT_BACKEND=<backend>] [-DDISTINCT=ON] -P portability_entry.cmake
# 1. `gooch info --json` under the configuration: the renderer key's fields
#    (from GL_RENDERER and GL_VERSION), GL_VERSION's major.minor,
#    GL_MAX_SAMPLES and the backend that made the context must be the
#    expected ones, so an environment that was not honoured fails here
#    (softpipe ignored would report llvmpipe, 4.5 and 4 samples). DISTINCT:
#    the key must also differ from the one the plain environment gives, or
#    the setting cannot be seen from GL on this machine and the entry would
#    pass whether or not it was honoured.
# 2. `gooch check` of the suite under the same configuration must pass, and
#    its results.json must carry the same renderer key: the check was judged
#    on the renderer step 1 proved, by that key's baselines.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" ENV "${ENV}")
string(REPLACE "|" ";" ARGS "${ARGS}")
set(run ${CMAKE_COMMAND} -E env ${ENV} ${GOOCH})
# The configuration as messages name it: the settings, not the cache folder.
set(setting ${ENV} ${ARGS})
list(FILTER setting EXCLUDE REGEX "^(MESA_SHADER_CACHE_DIR|GOOCH_STRICT_UNIFORMS)=")
list(JOIN setting " " setting)

execute_process(COMMAND ${run} info --json ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE info ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gooch info under '${setting}' failed (${rc}):\n${info}\n${err}")
endif()
string(JSON key GET "${info}" renderer_key key)
string(JSON renderer GET "${info}" renderer_key fields renderer)
string(JSON gl_major GET "${info}" gl major)
string(JSON gl_minor GET "${info}" gl minor)
string(JSON max_samples GET "${info}" gl max_samples)
string(JSON backend GET "${info}" backend)
string(JSON gl_renderer GET "${info}" gl renderer)
string(JSON gl_version GET "${info}" gl version)
set(seen "renderer key ${key}; GL_RENDERER '${gl_renderer}', GL_VERSION '${gl_version}', GL_MAX_SAMPLES ${max_samples}, backend ${backend}")
set(problems "")
if(NOT renderer STREQUAL EXPECT_RENDERER)
  list(APPEND problems "renderer ${renderer}, expected ${EXPECT_RENDERER}")
endif()
if(DEFINED EXPECT_BITS)
  string(JSON bits ERROR_VARIABLE no_bits GET "${info}" renderer_key fields bits)
  if(NOT bits STREQUAL EXPECT_BITS)
    list(APPEND problems "vector width '${bits}', expected ${EXPECT_BITS}")
  endif()
endif()
if(DEFINED EXPECT_GL AND NOT "${gl_major}.${gl_minor}" STREQUAL EXPECT_GL)
  list(APPEND problems "GL ${gl_major}.${gl_minor}, expected ${EXPECT_GL}")
endif()
if(DEFINED EXPECT_MAX_SAMPLES AND NOT max_samples EQUAL EXPECT_MAX_SAMPLES)
  list(APPEND problems "GL_MAX_SAMPLES ${max_samples}, expected ${EXPECT_MAX_SAMPLES}")
endif()
if(DEFINED EXPECT_BACKEND AND NOT backend STREQUAL EXPECT_BACKEND)
  list(APPEND problems "backend ${backend}, expected ${EXPECT_BACKEND}")
endif()
if(DISTINCT)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LP_NATIVE_VECTOR_WIDTH --unset=GALLIUM_OVERRIDE_CPU_CAPS
                          --unset=GALLIUM_DRIVER ${GOOCH} info --json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE plain ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gooch info in the plain environment failed (${rc}):\n${plain}\n${err}")
  endif()
  string(JSON plain_key GET "${plain}" renderer_key key)
  if(plain_key STREQUAL key)
    list(APPEND problems "the key ${key} is the plain environment's too: GL shows nothing of '${setting}' here")
  endif()
endif()
if(problems)
  list(JOIN problems "; " problems)
  message(FATAL_ERROR "the configuration '${setting}' was not honoured: ${problems}\n(${seen})")
endif()
message(STATUS "${seen}")

file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${run} check ${SUITE} ${ARGS} --out ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gooch check ${SUITE} under '${setting}' exited ${rc}:\n${out}\n${err}")
endif()
file(READ ${OUT}/results.json results)
string(JSON checked_key GET "${results}" renderer_key)
if(NOT checked_key STREQUAL key)
  message(FATAL_ERROR "the check ran on renderer key ${checked_key}, gooch info on ${key}")
endif()
message(STATUS "gooch check ${SUITE}: pass on ${checked_key}")
