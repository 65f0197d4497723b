gooch_add_test_binary(runner GL SOURCES case_hash_test.cpp case_renderer_test.cpp contact_sheet_test.cpp mesh_cache_test.cpp
  figure_measures_test.cpp silhouette_methods_test.cpp
  suite_runner_test.cpp case_truth_test.cpp renderer_key_test.cpp LIBS gooch_runner)
target_compile_definitions(runner_tests PRIVATE GOOCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(runner_tests PRIVATE PkgConfig::xxhash)
