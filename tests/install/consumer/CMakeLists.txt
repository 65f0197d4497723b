# A project of someone else's that checks its renders with gooch: configured
# against the installed package only (CMAKE_PREFIX_PATH), never the build tree.
cmake_minimum_required(VERSION 3.25)
project(gooch_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(gooch 0.1 REQUIRED)
find_package(GTest REQUIRED)
add_executable(consumer_test consumer_test.cpp)
target_link_libraries(consumer_test PRIVATE gooch::testing GTest::gtest_main)
