# Reports of a run: the JSON results file, JUnit XML, the HTML report and the
# console lines. GL-free.
find_package(pugixml REQUIRED)  # Debian's libpugixml-dev config
add_library(gooch_report STATIC json_results.cpp junit.cpp html_report.cpp console.cpp profile_report.cpp
  shard_merge.cpp durations.cpp ci_report.cpp)
gooch_target_defaults(gooch_report)
target_link_libraries(gooch_report PUBLIC gooch_compare gooch_core PUBLIC nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml)

# The HTML report's style sheet and script are files, embedded at build time
# (like shaders) and inlined into index.html so the report folder needs
# nothing else.
gooch_embed_files(gooch_report NAMESPACE gooch::report FUNCTION report_asset_table
  FILES harness/report/report.css harness/report/report.js harness/report/review.css harness/report/review.js)
