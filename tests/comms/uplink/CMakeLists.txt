find_package(GTest REQUIRED)

# The uplink library against real Cyclone readers on loopback, in-process.
add_executable(test_uplink test_report_builder.cpp test_uplink.cpp)
target_link_libraries(test_uplink PRIVATE sfc::uplink sfc::compress GTest::gtest_main)
target_include_directories(test_uplink PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../idl/support)
target_compile_definitions(test_uplink PRIVATE
  SFC_DDS_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml")
gtest_discover_tests(test_uplink TEST_PREFIX "uplink." PROPERTIES LABELS uplink)

# The brick and its subscribers as real processes.
if(TARGET sfc-listen AND TARGET sfc_plugin_sim_scanner)
  foreach(case routes sigkill security)
    add_test(NAME uplink.brick_${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/brick_end_to_end.sh $<TARGET_FILE:sfc-brick>
                     $<TARGET_FILE:sfc-listen> ${PROJECT_SOURCE_DIR}/configs ${case})
    set_tests_properties(uplink.brick_${case} PROPERTIES LABELS "uplink;e2e" TIMEOUT 600)
  endforeach()
endif()

# The shipped NCB brick against an emulated Geiger counter (the USB tests' umockdev testbed).
if(TARGET sfc_usb_emulation AND TARGET sfc_plugin_dose_rate)
  set(usb_tests ${PROJECT_SOURCE_DIR}/tests/sensors/usb)
  add_executable(test_ncb_brick test_ncb_brick.cpp ${usb_tests}/umockdev_main.cpp)
  target_link_libraries(test_ncb_brick PRIVATE sfc::core sfc::dds sfc::usb sfc_usb_emulation GTest::gtest)
  target_include_directories(test_ncb_brick PRIVATE ${usb_tests} ${CMAKE_CURRENT_SOURCE_DIR}/../idl/support)
  target_compile_definitions(test_ncb_brick PRIVATE
    SFC_DDS_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml"
    SFC_USB_DEVICES_DIR="${usb_tests}/devices"
    SFC_NCB_MANIFEST="${PROJECT_SOURCE_DIR}/configs/ncb.yaml")
  add_dependencies(test_ncb_brick sfc_plugin_gmc_geiger sfc_plugin_dose_rate sfc_plugin_dds_publisher)
  sfc_umockdev_test_emulator(test_ncb_brick)   # cross builds: tests/sensors/usb
  # Two labels: gtest_discover_tests splits a list value of PROPERTIES (LABELS "uplink;e2e" became
  # LABELS uplink, then e2e as a property name), so a script run after the discovered tests are
  # defined sets them on the list it names.
  gtest_discover_tests(test_ncb_brick TEST_PREFIX "uplink." TEST_LIST sfc_ncb_brick_tests PROPERTIES TIMEOUT 120)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/ncb_brick_labels.cmake
       "set_tests_properties(\${sfc_ncb_brick_tests} PROPERTIES LABELS \"uplink;e2e\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/ncb_brick_labels.cmake)
endif()
