# Suite files (suite.toml): cases as data, every value checked at parse time.
# GL-free: a case is described with the scene layer's camera and target specs.
add_library(gooch_suite STATIC suite_file.cpp shard_plan.cpp)
gooch_target_defaults(gooch_suite)
target_link_libraries(gooch_suite PUBLIC gooch_scene gooch_compare gooch_lighting gooch_models gooch_core PRIVATE PkgConfig::tomlplusplus PkgConfig::xxhash)
