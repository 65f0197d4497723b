# The stress suite (label stress): its helpers without GL (stress.unit) and
# every stress case in quick mode (stress.gl), plus the command's exit code.
add_executable(stress_tests stress_test.cpp)
gooch_target_defaults(stress_tests)
target_link_libraries(stress_tests PRIVATE gooch_test_main gooch_test_gl gooch_stress)
set(env "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache" "GOOCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "GOOCH_STRICT_UNIFORMS=1")
add_test(NAME stress.unit COMMAND stress_tests --gtest_filter=-Gl*)
set_tests_properties(stress.unit PROPERTIES LABELS "stress;unit" ENVIRONMENT "${env}" SKIP_RETURN_CODE 77)
add_test(NAME stress.gl COMMAND stress_tests --gtest_filter=Gl*)
set_tests_properties(stress.gl PROPERTIES LABELS "stress;gl" ENVIRONMENT "${env}" SKIP_RETURN_CODE 77)
set_property(GLOBAL APPEND PROPERTY GOOCH_TEST_ENTRIES "$<TARGET_FILE:stress_tests>|-Gl*|unit|stress.unit"
                                                       "$<TARGET_FILE:stress_tests>|Gl*|gl|stress.gl")
# The command itself: one quick case, its line and exit code 0.
add_test(NAME stress.cli COMMAND gooch stress --quick --filter geometry.target.1x1)
set_tests_properties(stress.cli PROPERTIES LABELS "stress;gl" ENVIRONMENT "${env}"
  PASS_REGULAR_EXPRESSION "geometry.target.1x1 .* PASS")
