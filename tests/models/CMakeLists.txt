gooch_add_test_binary(models NO_GL NO_OIIO
  SOURCES
    mesh_test.cpp
    mesh_sanity_test.cpp
    procedural_test.cpp
    mesh_import_test.cpp
    edge_extraction_test.cpp
    mesh_adjacency_test.cpp
    ply_reader_test.cpp
    stl_reader_test.cpp
  LIBS gooch_models)
target_compile_definitions(models_tests PRIVATE GOOCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
