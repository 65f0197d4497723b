# The portability matrix (issue 15): the paper suite and the samples = 1
# suite under every renderer configuration this machine offers, each judged
# by the baseline its renderer key selects (README, "Portability"). One
# `gooch check` process per suite and configuration.
#   llvmpipe-256         the default: 256-bit vectors, the CPU's own caps
#   llvmpipe-128         LP_NATIVE_VECTOR_WIDTH=128
#   caps-<x>             GALLIUM_OVERRIDE_CPU_CAPS=<x>, every value Mesa 22 honours
#   osmesa               --backend osmesa (llvmpipe through libOSMesa)
#   softpipe             GALLIUM_DRIVER=softpipe: GL 3.3, GL_MAX_SAMPLES 1, another rasteriser
set(configs
  "llvmpipe-256|"
  "llvmpipe-128|LP_NATIVE_VECTOR_WIDTH=128"
  "caps-nosse|GALLIUM_OVERRIDE_CPU_CAPS=nosse"
  "caps-sse|GALLIUM_OVERRIDE_CPU_CAPS=sse"
  "caps-sse2|GALLIUM_OVERRIDE_CPU_CAPS=sse2"
  "caps-sse3|GALLIUM_OVERRIDE_CPU_CAPS=sse3"
  "caps-ssse3|GALLIUM_OVERRIDE_CPU_CAPS=ssse3"
  "caps-sse4.1|GALLIUM_OVERRIDE_CPU_CAPS=sse4.1"
  "caps-avx|GALLIUM_OVERRIDE_CPU_CAPS=avx"
  "osmesa|--backend osmesa"
  "softpipe|GALLIUM_DRIVER=softpipe")
foreach(suite paper samples1)
  foreach(config ${configs})
    string(REPLACE "|" ";" parts "${config}")
    list(GET parts 0 name)
    list(LENGTH parts n)
    set(setting "")
    if(n GREATER 1)
      list(GET parts 1 setting)
    endif()
    set(env "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache;GOOCH_STRICT_UNIFORMS=1")
    set(args "")
    if(setting MATCHES "^--")
      separate_arguments(args UNIX_COMMAND "${setting}")
    elseif(NOT setting STREQUAL "")
      list(APPEND env "${setting}")
    endif()
    add_test(NAME portability.${suite}.${name}
             COMMAND gooch check ${PROJECT_SOURCE_DIR}/references/${suite} ${args}
                     --out ${PROJECT_BINARY_DIR}/portability/${suite}-${name})
    set_tests_properties(portability.${suite}.${name} PROPERTIES
      LABELS "portability;gl"
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
      ENVIRONMENT "${env}")
  endforeach()
endforeach()
