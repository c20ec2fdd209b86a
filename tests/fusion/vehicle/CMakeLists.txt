# One model per inspection (fusion/vehicle), against the simulator's ground truth.
if(TARGET sfc::sim)
  add_executable(test_vehicle vehicle_model_test.cpp)
  target_link_libraries(test_vehicle PRIVATE sfc::vehicle sfc::sim sfc::range GTest::gtest_main)
  target_compile_definitions(test_vehicle PRIVATE SFC_SCENES_DIR="${PROJECT_SOURCE_DIR}/configs/scenes")
  gtest_discover_tests(test_vehicle TEST_PREFIX "vehicle." PROPERTIES LABELS vehicle DISCOVERY_TIMEOUT 30)
endif()
