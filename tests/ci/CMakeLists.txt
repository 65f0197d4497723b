# The CI examples of docs/ci: they parse, and their commands, run here as N
# processes with the variables each CI system sets, shard, merge, annotate
# and attach as the docs say (tests/ci/ci_examples_test.py).
find_program(GOOCH_PYTHON3 python3 REQUIRED)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/ci_examples_test.py)
add_test(NAME ci.examples-parse COMMAND ${GOOCH_PYTHON3} ${script} parse --source ${PROJECT_SOURCE_DIR})
set_tests_properties(ci.examples-parse PROPERTIES LABELS unit)
foreach(system github gitlab)
  add_test(NAME ci.examples-${system}
           COMMAND ${GOOCH_PYTHON3} ${script} ${system} --source ${PROJECT_SOURCE_DIR} --gooch $<TARGET_FILE:gooch>
                   --work ${PROJECT_BINARY_DIR}/ci-examples/${system})
  set_tests_properties(ci.examples-${system} PROPERTIES
    LABELS "ci;gl"
    ENVIRONMENT "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache")
endforeach()
