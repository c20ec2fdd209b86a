find_package(PkgConfig REQUIRED)
pkg_check_modules(UMOCKDEV REQUIRED IMPORTED_TARGET umockdev-1.0>=0.16)
pkg_check_modules(LIBUSB_TEST REQUIRED IMPORTED_TARGET libusb-1.0)

# Pure tests: the framing protocol, the GMC protocol and CH340 settings; no emulation.
add_executable(test_usb_protocols test_usb_framing.cpp test_usb_gmc.cpp test_crc32_paths.cpp)
target_link_libraries(test_usb_protocols PRIVATE sfc::usb GTest::gtest_main)
gtest_discover_tests(test_usb_protocols TEST_PREFIX "usb." PROPERTIES LABELS usb)

# The libusb layer and the plugins against umockdev-emulated devices (main re-executes itself
# with libumockdev-preload.so).
# Cross builds: the emulator hands the arm64 test the preload library instead (the toolchain file
# says how); call before gtest_discover_tests, which reads the property.
function(sfc_umockdev_test_emulator target)
  if(CMAKE_CROSSCOMPILING AND SFC_UMOCKDEV_TEST_EMULATOR)
    set_property(TARGET ${target} PROPERTY CROSSCOMPILING_EMULATOR ${SFC_UMOCKDEV_TEST_EMULATOR})
  endif()
endfunction()

add_library(sfc_usb_emulation STATIC emulated_usb_device.cpp)
target_link_libraries(sfc_usb_emulation PUBLIC PkgConfig::UMOCKDEV)
target_compile_features(sfc_usb_emulation PUBLIC cxx_std_20)

add_executable(test_usb_device test_usb_device.cpp test_usb_gmc_device.cpp umockdev_main.cpp)
target_link_libraries(test_usb_device PRIVATE sfc::usb sfc_usb_emulation GTest::gtest)
target_compile_definitions(test_usb_device PRIVATE SFC_USB_DEVICES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/devices")
sfc_umockdev_test_emulator(test_usb_device)
gtest_discover_tests(test_usb_device TEST_PREFIX "usb." PROPERTIES LABELS usb TIMEOUT 60)

# The plugins in a brick, with a sink that records what they emitted.
set(SFC_BRICK_PLUGIN_DIR ${SFC_PLUGIN_OUTPUT_DIR})
set(SFC_PLUGIN_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
sfc_add_plugin(usb-test-sink SOURCES usb_test_sink.cpp NO_INSTALL)
add_executable(test_usb_plugins test_usb_plugins.cpp umockdev_main.cpp)
target_link_libraries(test_usb_plugins PRIVATE sfc::core sfc::usb sfc_usb_emulation GTest::gtest)
target_compile_definitions(test_usb_plugins PRIVATE SFC_USB_DEVICES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/devices"
                                                    SFC_BRICK_PLUGIN_DIR="${SFC_BRICK_PLUGIN_DIR}"
                                                    SFC_USB_TEST_PLUGIN_DIR="${SFC_PLUGIN_OUTPUT_DIR}")
add_dependencies(test_usb_plugins sfc_plugin_usb_test_sink sfc_plugin_usb_scanner sfc_plugin_gmc_geiger)
sfc_umockdev_test_emulator(test_usb_plugins)
gtest_discover_tests(test_usb_plugins TEST_PREFIX "usb." PROPERTIES LABELS usb TIMEOUT 60)

# Framing parse throughput; built, smoke-run by ctest with a tiny size.
add_executable(bench_usb_framing bench_usb_framing.cpp)
target_link_libraries(bench_usb_framing PRIVATE sfc::usb)
add_test(NAME usb.bench_framing_smoke COMMAND bench_usb_framing --megabytes 1)
set_tests_properties(usb.bench_framing_smoke PROPERTIES LABELS usb)
