gooch_add_test_binary(accept NO_GL SOURCES manifest_test.cpp bless_from_test.cpp LIBS gooch_accept nlohmann_json::nlohmann_json)
