# The paper suite as regression tests, each one `gooch` process for the whole
# suite: against the committed references, and against the ground truth.
set(paper ${PROJECT_SOURCE_DIR}/references/paper)
add_test(NAME regression.paper COMMAND gooch check ${paper} --out ${PROJECT_BINARY_DIR}/regression/paper)
add_test(NAME regression.paper-truth
         COMMAND gooch check ${paper} --against truth --out ${PROJECT_BINARY_DIR}/regression/paper-truth)
set_tests_properties(regression.paper regression.paper-truth PROPERTIES
  LABELS "regression;gl"
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  ENVIRONMENT "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache;GOOCH_STRICT_UNIFORMS=1")

# Users' own shaders run unmodified (issue 12): against their blessed
# references, and against the truth of the model they are judged by.
set(user_shaders ${PROJECT_SOURCE_DIR}/references/user-shaders)
add_test(NAME regression.user-shaders
         COMMAND gooch check ${user_shaders} --out ${PROJECT_BINARY_DIR}/regression/user-shaders)
add_test(NAME regression.user-shaders-truth
         COMMAND gooch check ${user_shaders} --against truth --out ${PROJECT_BINARY_DIR}/regression/user-shaders-truth)
set_tests_properties(regression.user-shaders regression.user-shaders-truth PROPERTIES
  LABELS "regression;gl"
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
  ENVIRONMENT "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache;GOOCH_STRICT_UNIFORMS=1")
