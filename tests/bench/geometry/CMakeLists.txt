# Geometry benchmarks: print figures, never fail on time. ctest only smoke-runs them on a tiny grid.
add_executable(bench_geometry_pipeline bench_geometry_pipeline.cpp)
target_link_libraries(bench_geometry_pipeline PRIVATE sfc::geometry)
target_include_directories(bench_geometry_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../fusion/geometry)
# The peer (PCL's OrganizedFastMesh) is optional: libpcl-dev is large, so the benchmark measures it
# only when PCL is installed and says so otherwise.
find_package(PCL 1.10 QUIET COMPONENTS common surface)
if(PCL_FOUND)
  target_sources(bench_geometry_pipeline PRIVATE pcl_peer.cpp)
  target_include_directories(bench_geometry_pipeline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(bench_geometry_pipeline PRIVATE pcl_surface pcl_common)
  target_compile_definitions(bench_geometry_pipeline PRIVATE SFC_BENCH_HAVE_PCL=1)
endif()
add_test(NAME geometry.bench_smoke COMMAND bench_geometry_pipeline --size 64 --passes 2 --repeat 1)
set_tests_properties(geometry.bench_smoke PROPERTIES LABELS geometry)


# The range-mesh and segment plugins' process() as the brick calls them, on the simulator's images
# (needs the host's loader, the simulator and both plugins in the build).
if(TARGET sfc::sim AND TARGET sfc::core AND TARGET sfc_plugin_range_mesh AND TARGET sfc_plugin_segment)
  find_package(yaml-cpp REQUIRED)
  add_executable(bench_range_plugins bench_range_plugins.cpp)
  target_link_libraries(bench_range_plugins PRIVATE sfc::core sfc::manifest sfc::sim sfc::range yaml-cpp)
  add_dependencies(bench_range_plugins sfc_plugin_range_mesh sfc_plugin_segment)
  target_compile_definitions(bench_range_plugins PRIVATE
    SFC_BENCH_SCENES_DIR="${PROJECT_SOURCE_DIR}/configs/scenes"
    SFC_BENCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
    SFC_BENCH_PLUGIN_DIR="$<TARGET_FILE_DIR:sfc_plugin_range_mesh>")
  add_test(NAME geometry.bench_range_plugins_smoke COMMAND bench_range_plugins --images 1 --repeat 1 --profiles 128)
  set_tests_properties(geometry.bench_range_plugins_smoke PROPERTIES LABELS geometry)
endif()

# The toolbox (sfc integrate, sfc register) on real multi-view range scans with their .conf poses
# (data not shipped: see docs/geometry.md); run by hand, not by ctest.
if(TARGET sfc_mesh_cli AND TARGET sfc::superquadric)
  add_executable(bench_range_scans bench_range_scans.cpp)
  target_link_libraries(bench_range_scans PRIVATE sfc_mesh_cli sfc::superquadric)
  target_include_directories(bench_range_scans PRIVATE ${PROJECT_SOURCE_DIR}/tools/mesh)
  target_compile_definitions(bench_range_scans PRIVATE SFC_BENCH_TOOLS_DIR="$<TARGET_FILE_DIR:sfc-integrate>")
  add_dependencies(bench_range_scans sfc-integrate sfc-register)
endif()
# ctest smoke-runs it on the tools test's synthetic views (an ellipsoid, six range_grid PLYs + .conf).
if(TARGET bench_range_scans AND TARGET test_mesh_tools)
  set(_views ${CMAKE_CURRENT_BINARY_DIR}/range_scans_smoke)
  add_test(NAME geometry.bench_range_scans_smoke
           COMMAND sh -c "'$<TARGET_FILE:test_mesh_tools>' --write-views '${_views}' && '$<TARGET_FILE:bench_range_scans>' --conf '${_views}/views.conf' --trials 1")
  set_tests_properties(geometry.bench_range_scans_smoke PROPERTIES LABELS geometry)
endif()
