# The fusion plugins in a running brick, on the simulator's sedan scene.
add_test(NAME fusion_plugins.range_chain
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/range_chain.sh $<TARGET_FILE:sfc-brick> ${PROJECT_SOURCE_DIR}/configs/ranger3d-per-image.yaml)
set_tests_properties(fusion_plugins.range_chain PROPERTIES LABELS "fusion_plugins" TIMEOUT 600)
add_test(NAME fusion_plugins.vehicle_chain
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vehicle_chain.sh $<TARGET_FILE:sfc-brick> ${PROJECT_SOURCE_DIR}/configs/ranger3d-local.yaml)
set_tests_properties(fusion_plugins.vehicle_chain PROPERTIES LABELS "fusion_plugins" TIMEOUT 600)
