# Runs suites: the case renderer (plan, caches, passes), render/check/bless
# loops, provenance, and the figures' contact sheets.
add_library(gooch_runner STATIC case_renderer.cpp case_truth.cpp case_hash.cpp mesh_cache.cpp suite_runner.cpp reference_prefetch.cpp provenance.cpp renderer_key.cpp isolated_run.cpp contact_sheet.cpp
  figure_measures.cpp)
gooch_target_defaults(gooch_runner)
target_link_libraries(gooch_runner PUBLIC gooch_suite gooch_report gooch_render gooch_models gooch_truth gooch_image_io gooch_accept
  PRIVATE PkgConfig::xxhash nlohmann_json::nlohmann_json Threads::Threads)
