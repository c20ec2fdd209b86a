# Plugins built for the tests live outside the brick's plugin directory.
set(SFC_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/plugins)
find_package(GTest REQUIRED)
include(GoogleTest)

sfc_add_present_subdirectories(core plugins fusion sensors comms tools bench configs fuzz)
