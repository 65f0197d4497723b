add_library(gooch_models STATIC mesh.cpp mesh_adjacency.cpp mesh_sanity.cpp procedural.cpp mesh_import.cpp ply_reader.cpp stl_reader.cpp
            edge_extraction.cpp)
gooch_target_defaults(gooch_models)
target_link_libraries(gooch_models PUBLIC gooch_core glm::glm PRIVATE assimp::assimp)
