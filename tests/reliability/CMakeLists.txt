# Hostile input and failing output, end to end through the gooch command
# (issue 11): full disks, file-size limits, stale temporaries, paths and
# names that try to leave their folders, inputs that could hang or exhaust
# memory, values out of their documented ranges (corpora under corpus/, each
# file stating the exit code and message it must give).
gooch_add_test_binary(reliability GL
  SOURCES full_disk_test.cpp hostile_values_test.cpp hostile_paths_test.cpp hostile_reads_test.cpp
          mesh_formats_test.cpp mesh_warnings_test.cpp never_internal_test.cpp resource_caps_test.cpp
  LIBS gooch_image_io gooch_models nlohmann_json::nlohmann_json)
target_compile_definitions(reliability_tests PRIVATE GOOCH_BINARY="$<TARGET_FILE:gooch>"
                                                     GOOCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(reliability_tests gooch)
math(EXPR timeout "300 * ${GOOCH_TEST_TIME_FACTOR}")
set_tests_properties(reliability.unit reliability.gl PROPERTIES TIMEOUT ${timeout})
