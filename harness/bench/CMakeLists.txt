# `gooch bench`: the quality knobs of each case swept, timed against floors
# and measured against the ground truth; CSV, JSON, a gnuplot plot with the
# Pareto front, and an index page.
add_library(gooch_bench STATIC bench.cpp bench_floor.cpp bench_output.cpp bench_scale.cpp)
gooch_target_defaults(gooch_bench)
target_link_libraries(gooch_bench PUBLIC gooch_runner gooch_render gooch_compare gooch_suite nlohmann_json::nlohmann_json
  PRIVATE gooch_report)
# The plot script is tools/plot_bench.gp (harness/core/data_files.h; GOOCH_PLOT_SCRIPT overrides it).
