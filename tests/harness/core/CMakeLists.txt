gooch_add_test_binary(core NO_GL NO_OIIO
  SOURCES fields_test.cpp files_test.cpp parallel_for_test.cpp paths_test.cpp portable_random_test.cpp printf_text_test.cpp
    renderer_key_test.cpp profile_test.cpp
  LIBS gooch_core)
