# The threat check: an inspection's underside against its vehicle's reference.
add_executable(test_threat threat_test.cpp)
target_link_libraries(test_threat PRIVATE sfc::threat GTest::gtest_main)
gtest_discover_tests(test_threat TEST_PREFIX "threat." PROPERTIES LABELS threat DISCOVERY_TIMEOUT 30)

add_test(NAME threat.chain
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/threat_chain.sh $<TARGET_FILE:sfc-brick> ${PROJECT_SOURCE_DIR}/configs/scenes
                 ${PROJECT_SOURCE_DIR}/configs/calibration/sim-ranger.yaml $<TARGET_FILE:sfc-reference>)
set_tests_properties(threat.chain PROPERTIES LABELS "threat" TIMEOUT 600)
