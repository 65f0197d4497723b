gooch_add_test_binary(core SOURCES files_test.cpp paths_test.cpp LIBS gooch_core NO_GL NO_OIIO)
