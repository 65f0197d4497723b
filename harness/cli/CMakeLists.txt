add_executable(gooch main.cpp commands.cpp ci_outputs.cpp review_command.cpp info_command.cpp sample_command.cpp suite_commands.cpp figures_command.cpp bench_command.cpp stress_command.cpp compare_command.cpp shader_info_command.cpp mesh_info_command.cpp)
gooch_target_defaults(gooch)
target_link_libraries(gooch PRIVATE gooch_bench gooch_runner gooch_accept gooch_review gooch_stress gooch_render CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(gooch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
