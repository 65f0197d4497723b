gooch_add_test_binary(harness GL
  SOURCES
    gl/context_test.cpp
    gl/gl_object_test.cpp
    render/render_target_test.cpp
    render/shader_source_test.cpp
    render/line_pass_test.cpp
    render/lighting_binding_test.cpp
    render/user_program_test.cpp
    render/program_test.cpp
    render/surface_pass_test.cpp
    cli/cli_test.cpp
    cli/profile_test.cpp
  LIBS gooch_render gooch_image_io)
target_compile_definitions(harness_tests PRIVATE GOOCH_BINARY="$<TARGET_FILE:gooch>" GOOCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GOOCH_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
add_dependencies(harness_tests gooch)

# The image commands (compare, check --images, render's formats, bless
# round trips, truth --analytic-sphere) end to end through the gooch binary,
# on image files written by the tests; Gl* suites run gooch render/check.
gooch_add_test_binary(cli GL
  SOURCES cli/compare_command_test.cpp cli/check_images_test.cpp cli/baselines_test.cpp cli/bless_from_test.cpp
          cli/mesh_info_test.cpp
  LIBS gooch_image_io gooch_compare gooch_accept nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE GOOCH_BINARY="$<TARGET_FILE:gooch>" GOOCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests gooch)

# Further areas of harness/ with test binaries of their own.
foreach(area core compare image_io report truth scene suite runner bench accept)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
