# The portability matrix: the paper suite and the samples = 1 suite under
# every renderer configuration whose effect GL shows, each judged by the
# baseline its renderer key selects (README, "Portability"). Each entry first
# proves what rendered from what the driver reports (portability_entry.cmake:
# the key's fields from GL_RENDERER and GL_VERSION, GL_VERSION's number,
# GL_MAX_SAMPLES, the backend), then checks the suite on it.
#   name         setting                               the driver must report
#   llvmpipe-256 LP_NATIVE_VECTOR_WIDTH=256            llvmpipe, 256 bits (samples1 only: the paper
#                                                      suite at the default is regression.paper)
#   llvmpipe-128 LP_NATIVE_VECTOR_WIDTH=128            llvmpipe, 128 bits, a key the plain environment
#                                                      does not give
#   caps-<x>     GALLIUM_OVERRIDE_CPU_CAPS=<x>         llvmpipe, 128 bits, likewise: the caps below AVX
#                                                      halve the vector width; which of them ran GL does
#                                                      not say, so they share llvmpipe-128's key
#   osmesa       --backend osmesa                      a context made by libOSMesa
#   softpipe     GALLIUM_DRIVER=softpipe               softpipe, GL 3.3, GL_MAX_SAMPLES 1
# Not an entry: GALLIUM_OVERRIDE_CPU_CAPS=avx keeps llvmpipe's 256 bits, so
# nothing GL reports tells it from the default; it would pass ignored.
set(configs
  "llvmpipe-256|LP_NATIVE_VECTOR_WIDTH=256||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=256"
  "llvmpipe-128|LP_NATIVE_VECTOR_WIDTH=128||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "caps-nosse|GALLIUM_OVERRIDE_CPU_CAPS=nosse||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "caps-sse|GALLIUM_OVERRIDE_CPU_CAPS=sse||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "caps-sse2|GALLIUM_OVERRIDE_CPU_CAPS=sse2||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "caps-sse3|GALLIUM_OVERRIDE_CPU_CAPS=sse3||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "caps-ssse3|GALLIUM_OVERRIDE_CPU_CAPS=ssse3||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "caps-sse4.1|GALLIUM_OVERRIDE_CPU_CAPS=sse4.1||-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BITS=128|-DDISTINCT=ON"
  "osmesa||--backend osmesa|-DEXPECT_RENDERER=llvmpipe|-DEXPECT_BACKEND=osmesa"
  "softpipe|GALLIUM_DRIVER=softpipe||-DEXPECT_RENDERER=softpipe|-DEXPECT_GL=3.3|-DEXPECT_MAX_SAMPLES=1")
set(common_env "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache|GOOCH_STRICT_UNIFORMS=1")
foreach(suite paper samples1)
  foreach(config ${configs})
    string(REPLACE "|" ";" parts "${config}")
    list(POP_FRONT parts name setting args)
    if(suite STREQUAL "paper" AND name STREQUAL "llvmpipe-256")
      continue()  # regression.paper
    endif()
    set(env "${common_env}")
    if(NOT setting STREQUAL "")
      string(APPEND env "|${setting}")
    endif()
    string(REPLACE " " "|" args "${args}")
    add_test(NAME portability.${suite}.${name}
             COMMAND ${CMAKE_COMMAND} -DGOOCH=$<TARGET_FILE:gooch> -DSUITE=${PROJECT_SOURCE_DIR}/references/${suite}
                     -DOUT=${PROJECT_BINARY_DIR}/portability/${suite}-${name} "-DENV=${env}" "-DARGS=${args}" ${parts}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/portability_entry.cmake)
    set_tests_properties(portability.${suite}.${name} PROPERTIES LABELS "portability;gl"
                         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  endforeach()
endforeach()

# The entry itself fails when a configuration is not honoured: softpipe's
# expectations with GALLIUM_DRIVER left out (as if Mesa ignored it) must be
# refused at the first step, naming each thing the driver reported instead.
add_test(NAME portability.detects-an-ignored-configuration
         COMMAND ${CMAKE_COMMAND} -DGOOCH=$<TARGET_FILE:gooch> -DSUITE=${PROJECT_SOURCE_DIR}/references/samples1
                 -DOUT=${PROJECT_BINARY_DIR}/portability/ignored "-DENV=--unset=GALLIUM_DRIVER|${common_env}"
                 -DEXPECT_RENDERER=softpipe -DEXPECT_GL=3.3 -DEXPECT_MAX_SAMPLES=1
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/portability_entry.cmake)
set_tests_properties(portability.detects-an-ignored-configuration PROPERTIES LABELS "portability;gl"
  PASS_REGULAR_EXPRESSION "was not honoured:[ \n]+renderer[ \n]+llvmpipe,[ \n]+expected[ \n]+softpipe;[ \n]+GL[ \n]+4\\.[0-9],[ \n]+expected[ \n]+3\\.3;[ \n]+GL_MAX_SAMPLES[ \n]+[2-9][0-9]*,[ \n]+expected[ \n]+1")
# And an override GL cannot show is refused, not passed: on a CPU with AVX,
# GALLIUM_OVERRIDE_CPU_CAPS=avx keeps the plain environment's key.
add_test(NAME portability.detects-an-unobservable-configuration
         COMMAND ${CMAKE_COMMAND} -DGOOCH=$<TARGET_FILE:gooch> -DSUITE=${PROJECT_SOURCE_DIR}/references/samples1
                 -DOUT=${PROJECT_BINARY_DIR}/portability/unobservable "-DENV=${common_env}|GALLIUM_OVERRIDE_CPU_CAPS=avx"
                 -DEXPECT_RENDERER=llvmpipe -DDISTINCT=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/portability_entry.cmake)
set_tests_properties(portability.detects-an-unobservable-configuration PROPERTIES LABELS "portability;gl"
  PASS_REGULAR_EXPRESSION "is the plain[ \n]+environment's too: GL shows nothing of")
