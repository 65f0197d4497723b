gooch_add_test_binary(scene NO_GL NO_OIIO SOURCES user_shader_test.cpp LIBS gooch_scene)
