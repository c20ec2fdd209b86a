add_executable(bench_threat bench_threat.cpp)
target_link_libraries(bench_threat PRIVATE sfc::vehicle sfc::threat sfc::sim sfc::range)
target_compile_definitions(bench_threat PRIVATE SFC_SCENES_DIR="${PROJECT_SOURCE_DIR}/configs/scenes")
