# `gooch review`: a run's report served on 127.0.0.1 with buttons that accept
# its images (harness/accept/). GL-free. HTTP from Debian's cpp-httplib.
pkg_check_modules(cpp_httplib REQUIRED IMPORTED_TARGET cpp-httplib)  # libcpp-httplib-dev
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(gooch_review STATIC review_server.cpp)
gooch_target_defaults(gooch_review)
target_link_libraries(gooch_review PUBLIC gooch_accept
  PRIVATE PkgConfig::cpp_httplib OpenSSL::Crypto nlohmann_json::nlohmann_json Threads::Threads)
