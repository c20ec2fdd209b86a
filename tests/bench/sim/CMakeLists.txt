add_executable(bench_sim_profiles profiles_per_second.cpp)
target_link_libraries(bench_sim_profiles PRIVATE sfc::sim)
target_compile_definitions(bench_sim_profiles PRIVATE SFC_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/scenes")
# Smoke run only: a few hundred profiles, so the suite proves the benchmark works.
add_test(NAME sim.bench_profiles_smoke COMMAND bench_sim_profiles --profiles 200)
set_tests_properties(sim.bench_profiles_smoke PROPERTIES LABELS sim)
