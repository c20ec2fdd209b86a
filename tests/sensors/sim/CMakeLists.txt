find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_sim_scene scene_test.cpp trajectory_test.cpp)
target_link_libraries(test_sim_scene PRIVATE sfc::sim GTest::gtest_main)
target_compile_definitions(test_sim_scene PRIVATE SFC_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/scenes")
gtest_discover_tests(test_sim_scene TEST_PREFIX "sim." PROPERTIES LABELS sim)

add_executable(test_sim_scan scan_test.cpp ray_caster_test.cpp)
target_link_libraries(test_sim_scan PRIVATE sfc::sim GTest::gtest_main)
gtest_discover_tests(test_sim_scan TEST_PREFIX "sim." PROPERTIES LABELS sim)

add_executable(test_sim_vehicles vehicle_scenes_test.cpp scene_generator_test.cpp)
target_link_libraries(test_sim_vehicles PRIVATE sfc::sim GTest::gtest_main)
target_compile_definitions(test_sim_vehicles PRIVATE SFC_SCENES_DIR="${PROJECT_SOURCE_DIR}/configs/scenes")
gtest_discover_tests(test_sim_vehicles TEST_PREFIX "sim." PROPERTIES LABELS sim)
