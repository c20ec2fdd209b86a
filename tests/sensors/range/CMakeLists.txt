find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_range_types calibration_test.cpp range_image_test.cpp organized_points_test.cpp)
target_link_libraries(test_range_types PRIVATE sfc::range GTest::gtest_main)
gtest_discover_tests(test_range_types TEST_PREFIX "range." PROPERTIES LABELS range)

add_executable(test_range_files scan_format_test.cpp image_files_test.cpp)
target_link_libraries(test_range_files PRIVATE sfc::range GTest::gtest_main)
gtest_discover_tests(test_range_files TEST_PREFIX "range." PROPERTIES LABELS range)
