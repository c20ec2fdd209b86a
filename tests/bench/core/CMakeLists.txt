add_executable(bench_host bench_host.cpp)
target_link_libraries(bench_host PRIVATE sfc::core)
target_compile_definitions(bench_host PRIVATE SFC_TEST_PLUGIN_DIR="${SFC_TEST_PLUGIN_DIR}"
                                              SFC_BRICK_EXE="$<TARGET_FILE:sfc-brick>")
add_dependencies(bench_host sfc_test_plugins sfc-brick sfc_plugin_ticker sfc_plugin_scale sfc_plugin_console)
# A smoke run with a tiny size keeps the benchmark working; the figures come from a full run.
add_test(NAME bench.host_smoke COMMAND bench_host 2000)
set_tests_properties(bench.host_smoke PROPERTIES LABELS "bench")
