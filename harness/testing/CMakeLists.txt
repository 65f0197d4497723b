# gooch's comparison inside other people's GoogleTest tests
# (image_expectations.h: EXPECT_IMAGE_MATCHES and friends). Installed with
# the CMake package (cmake/GoochInstall.cmake) as gooch::testing.
find_package(GTest REQUIRED)
add_library(gooch_testing STATIC image_expectations.cpp)
gooch_target_defaults(gooch_testing)
target_link_libraries(gooch_testing PUBLIC gooch_compare gooch_image_io GTest::gtest)
