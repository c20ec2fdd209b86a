# Benchmarks of the comms chain; they print figures and never fail on time (docs/comms.md).
add_executable(bench_comms_report_size bench_report_size.cpp)
target_link_libraries(bench_comms_report_size PRIVATE sfc::dds sfc::compress)
# The XCDR size of a report from the sertype's own codec (byte-equal to idlc's, tests/comms/dds).
target_include_directories(bench_comms_report_size PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../comms/idl/support
                           ${PROJECT_SOURCE_DIR}/comms/dds/src)
target_compile_definitions(bench_comms_report_size PRIVATE
  SFC_DDS_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml"
  SFC_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")

# A flat keyed type like ddsperf's, for --raw-flat (bench_flat.idl says why).
idlc_generate(TARGET bench_comms_flat_type FILES ${CMAKE_CURRENT_SOURCE_DIR}/bench_flat.idl
              WARNINGS no-implicit-extensibility)
add_executable(bench_comms_dds bench_dds.cpp)
target_link_libraries(bench_comms_dds PRIVATE sfc::dds bench_comms_flat_type)
target_include_directories(bench_comms_dds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../comms/idl/support
                           ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(bench_comms_dds PRIVATE
  SFC_DDS_LOOPBACK_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../../configs/dds/loopback.xml")

# Smoke runs with tiny sizes so the benchmarks keep working; the figures come from full runs.
add_test(NAME compress.bench_report_size_smoke COMMAND bench_comms_report_size --vertices 2000)
add_test(NAME dds.bench_dds_smoke COMMAND bench_comms_dds --samples 20 --blobs 10 --no-ddsperf)
add_test(NAME dds.bench_dds_raw_smoke COMMAND bench_comms_dds --modes raw,flat,listener --samples 20 --blobs 10 --no-ddsperf)
set_tests_properties(compress.bench_report_size_smoke PROPERTIES LABELS compress TIMEOUT 60)
# A 3-pass sedan inspection through the real brick (sim-scanner, vehicle-model, dds-publisher), its
# reports received over DDS: the final report's content, its size, the seed's data reduction beaten.
if(TARGET sfc_plugin_vehicle_model AND TARGET sfc_plugin_sim_scanner AND TARGET sfc_plugin_dds_publisher)
  add_test(NAME uplink.inspection_report COMMAND bench_comms_report_size --vertices 2000 --brick $<TARGET_FILE:sfc-brick> --check)
  set_tests_properties(uplink.inspection_report PROPERTIES LABELS "uplink;e2e" TIMEOUT 300)
endif()
set_tests_properties(dds.bench_dds_smoke dds.bench_dds_raw_smoke PROPERTIES LABELS dds TIMEOUT 60)
# A smoke run prints -1 for a mode whose echo peer never answered; the figures are not checked.
set_tests_properties(dds.bench_dds_smoke dds.bench_dds_raw_smoke PROPERTIES FAIL_REGULAR_EXPRESSION
                     "did not appear;PONG WAS LOST;INCOMPLETE; -1\\.0 us")
