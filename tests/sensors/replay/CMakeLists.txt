find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_replay recording_test.cpp player_test.cpp recorder_test.cpp ply_range_grid_test.cpp)
target_link_libraries(test_replay PRIVATE sfc::replay GTest::gtest_main)
gtest_discover_tests(test_replay TEST_PREFIX "replay." PROPERTIES LABELS replay)

# The plugins in the real host (sfc-brick), on a pass recorded by sfc scan.
set(SFC_REPLAY_SCENE ${PROJECT_SOURCE_DIR}/configs/scenes/sedan_exhaust.yaml)
add_test(NAME replay.brick_record_replay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_brick.sh $<TARGET_FILE:sfc-brick> $<TARGET_FILE:sfc-scan>
                 ${SFC_REPLAY_SCENE})
set_tests_properties(replay.brick_record_replay PROPERTIES LABELS replay TIMEOUT 300)
add_test(NAME replay.brick_range_chain
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_chain.sh $<TARGET_FILE:sfc-brick> $<TARGET_FILE:sfc-scan>
                 ${PROJECT_SOURCE_DIR}/configs/ranger3d-replay.yaml ${SFC_REPLAY_SCENE})
set_tests_properties(replay.brick_range_chain PROPERTIES LABELS replay TIMEOUT 600)
