# Accepting a run's own images as baselines: the manifest a check writes
# into results.json, and `gooch bless --from` (which `gooch review` calls).
# GL-free. SHA-256 from OpenSSL's libcrypto.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # Debian's libssl-dev
add_library(gooch_accept STATIC manifest.cpp bless_from.cpp)
gooch_target_defaults(gooch_accept)
target_link_libraries(gooch_accept PUBLIC gooch_suite gooch_report gooch_image_io
  PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)
