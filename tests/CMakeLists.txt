find_package(GTest REQUIRED)
add_executable(tide_tests placeholder_test.cpp)
target_link_libraries(tide_tests PRIVATE tide_core GTest::gtest_main)
