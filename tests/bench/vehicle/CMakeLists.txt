add_executable(bench_vehicle bench_vehicle.cpp)
target_link_libraries(bench_vehicle PRIVATE sfc::vehicle sfc::sim sfc::range)
target_compile_definitions(bench_vehicle PRIVATE SFC_SCENES_DIR="${PROJECT_SOURCE_DIR}/configs/scenes")
