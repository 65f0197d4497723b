gooch_add_test_binary(truth NO_GL NO_OIIO SOURCES truth_renderer_test.cpp LIBS gooch_truth)
