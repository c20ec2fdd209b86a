# The geometry tools' executables on real files (synthetic range_grid PLY, organized PCD, .conf, a
# scan directory, a PGM with its calibration).
if(TARGET sfc-mesh AND TARGET sfc::range)
  find_package(GTest REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  include(GoogleTest)
  add_executable(test_mesh_tools mesh_tools_test.cpp)
  target_link_libraries(test_mesh_tools PRIVATE sfc::geometry sfc::range GTest::gtest nlohmann_json::nlohmann_json)
  target_include_directories(test_mesh_tools PRIVATE ${PROJECT_SOURCE_DIR}/tests/fusion/geometry ${PROJECT_SOURCE_DIR}/tests/sensors/range)
  target_compile_definitions(test_mesh_tools PRIVATE SFC_MESH_TOOLS_DIR="$<TARGET_FILE_DIR:sfc-mesh>")
  add_dependencies(test_mesh_tools sfc-mesh sfc-register sfc-integrate)
  gtest_discover_tests(test_mesh_tools TEST_PREFIX "tools.mesh." PROPERTIES LABELS tools DISCOVERY_TIMEOUT 30)
endif()
