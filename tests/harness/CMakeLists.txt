gooch_add_test_binary(harness GL
  SOURCES
    gl/context_test.cpp
    gl/gl_object_test.cpp
    render/render_target_test.cpp
    render/shader_source_test.cpp
    render/line_pass_test.cpp
    render/lighting_binding_test.cpp
    cli/cli_test.cpp
  LIBS gooch_render gooch_image_io)
target_compile_definitions(harness_tests PRIVATE GOOCH_BINARY="$<TARGET_FILE:gooch>")
add_dependencies(harness_tests gooch)

# Further areas of harness/ with test binaries of their own.
foreach(area core compare image_io report truth suite runner bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
