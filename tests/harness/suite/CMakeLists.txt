gooch_add_test_binary(suite NO_GL NO_OIIO SOURCES case_spec_test.cpp suite_file_test.cpp suite_file_shader_test.cpp shard_plan_test.cpp LIBS gooch_suite)
target_compile_definitions(suite_tests PRIVATE GOOCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
