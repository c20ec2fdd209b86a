add_executable(sfc-bench-superquadric ems_benchmark.cpp)
target_link_libraries(sfc-bench-superquadric PRIVATE sfc::superquadric)
if(BUILD_TESTING)
  # Smoke run only: two trials of each setting; the figures come from a full run (docs/superquadrics.md).
  add_test(NAME superquadric.bench_smoke COMMAND sfc-bench-superquadric --trials 2)
  set_tests_properties(superquadric.bench_smoke PROPERTIES LABELS superquadric TIMEOUT 60)
endif()

# The brick's fit stage on recorded part sets (x y z label text), single-threaded CPU time.
add_executable(sfc-bench-superquadric-parts parts_benchmark.cpp)
target_link_libraries(sfc-bench-superquadric-parts PRIVATE sfc::superquadric sfc::geometry)
