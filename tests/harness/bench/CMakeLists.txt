gooch_add_test_binary(bench GL SOURCES bench_test.cpp LIBS gooch_bench nlohmann_json::nlohmann_json)
target_compile_definitions(bench_tests PRIVATE GOOCH_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               GOOCH_BINARY="$<TARGET_FILE:gooch>")
add_dependencies(bench_tests gooch)
