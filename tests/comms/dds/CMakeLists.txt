find_package(GTest REQUIRED)

# A second process on the same domain, so that tests cross a real socket (participants in one
# process share one Cyclone domain and deliver locally).
add_executable(test_dds_peer_publisher peer_publisher.cpp)
target_link_libraries(test_dds_peer_publisher PRIVATE sfc::dds)
target_include_directories(test_dds_peer_publisher PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../idl/support)

add_executable(test_dds_endpoints test_partitions.cpp test_durability.cpp test_errors.cpp test_cross_process.cpp
  test_take_reuse.cpp test_notify.cpp)
target_link_libraries(test_dds_endpoints PRIVATE sfc::dds GTest::gtest_main)
target_include_directories(test_dds_endpoints PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../idl/support)
target_compile_definitions(test_dds_endpoints PRIVATE
  SFC_DDS_LOOPBACK_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/dds/loopback.xml"
  SFC_DDS_LARGE_SAMPLES_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/dds/large-samples.xml"
  SFC_DDS_PEER_PUBLISHER="$<TARGET_FILE:test_dds_peer_publisher>")
add_dependencies(test_dds_endpoints test_dds_peer_publisher)
gtest_discover_tests(test_dds_endpoints TEST_PREFIX "dds." PROPERTIES LABELS dds)

# The report topic's own sertype against Cyclone's idlc serializer (it uses sfc_dds's private
# headers in comms/dds/src and the peer publisher on both serialization paths).
add_executable(test_dds_report_sertype test_report_sertype.cpp)
target_link_libraries(test_dds_report_sertype PRIVATE sfc::dds GTest::gtest_main)
target_include_directories(test_dds_report_sertype PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../idl/support
  ${PROJECT_SOURCE_DIR}/comms/dds/src)
target_compile_definitions(test_dds_report_sertype PRIVATE
  SFC_DDS_LOOPBACK_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/dds/loopback.xml"
  SFC_DDS_PEER_PUBLISHER="$<TARGET_FILE:test_dds_peer_publisher>")
add_dependencies(test_dds_report_sertype test_dds_peer_publisher)
gtest_discover_tests(test_dds_report_sertype TEST_PREFIX "dds." PROPERTIES LABELS dds)

# The subscriber tool (tools/listen): its library in-process, and the sfc-listen binary end to end.
if(TARGET sfc-listen)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(test_listen_tool test_listen_library.cpp test_listen_end_to_end.cpp)
  target_link_libraries(test_listen_tool PRIVATE sfc::listen sfc::dds nlohmann_json::nlohmann_json GTest::gtest_main)
  target_include_directories(test_listen_tool PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../idl/support)
  target_compile_definitions(test_listen_tool PRIVATE
    SFC_DDS_LOOPBACK_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/dds/loopback.xml"
    SFC_LISTEN_EXECUTABLE="$<TARGET_FILE:sfc-listen>")
  add_dependencies(test_listen_tool sfc-listen)
  gtest_discover_tests(test_listen_tool TEST_PREFIX "listen." PROPERTIES LABELS listen)
endif()
