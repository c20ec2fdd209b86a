# Geometry benchmarks: print figures, never fail on time. ctest only smoke-runs them on a tiny grid.
add_executable(bench_geometry_pipeline bench_geometry_pipeline.cpp)
target_link_libraries(bench_geometry_pipeline PRIVATE sfc::geometry)
target_include_directories(bench_geometry_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../fusion/geometry)
add_test(NAME geometry.bench_smoke COMMAND bench_geometry_pipeline --size 64 --passes 2 --repeat 1)
set_tests_properties(geometry.bench_smoke PROPERTIES LABELS geometry)
