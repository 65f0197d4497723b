find_package(pugixml REQUIRED)  # the tests parse the XML and XHTML they check
gooch_add_test_binary(report NO_GL NO_OIIO
  SOURCES
    json_results_test.cpp
    junit_test.cpp
    html_report_test.cpp
    console_test.cpp
    shard_merge_test.cpp
    ci_report_test.cpp
    durations_test.cpp
  LIBS gooch_report pugixml::pugixml)
