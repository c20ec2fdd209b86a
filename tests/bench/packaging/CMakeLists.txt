# Footprint benchmark of the NCB brick (docs/benchmarks.md, Footprint): start-up to the first report
# a subscriber sees, with the real sfc-brick and sfc-listen processes and the emulated GMC-320.
# It prints figures and never fails on time.
set(usb_tests ${PROJECT_SOURCE_DIR}/tests/sensors/usb)
add_executable(bench_ncb_first_report bench_ncb_first_report.cpp)
target_link_libraries(bench_ncb_first_report PRIVATE sfc::usb sfc_usb_emulation)
target_include_directories(bench_ncb_first_report PRIVATE ${usb_tests})
target_compile_definitions(bench_ncb_first_report PRIVATE
  SFC_BRICK_BINARY="$<TARGET_FILE:sfc-brick>"
  SFC_LISTEN_BINARY="$<TARGET_FILE:sfc-listen>"
  SFC_NCB_MANIFEST="${PROJECT_SOURCE_DIR}/configs/ncb.yaml"
  SFC_DDS_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/configs/dds/loopback.xml"
  SFC_USB_DEVICES_DIR="${usb_tests}/devices")
add_dependencies(bench_ncb_first_report sfc-brick sfc-listen sfc_plugin_gmc_geiger sfc_plugin_dose_rate
                 sfc_plugin_dds_publisher)
# A smoke run (one start) so the benchmark keeps working; the figures come from `--runs 5`.
add_test(NAME packaging.bench_ncb_first_report_smoke COMMAND bench_ncb_first_report --runs 1)
set_tests_properties(packaging.bench_ncb_first_report_smoke PROPERTIES LABELS "packaging;bench" TIMEOUT 120)
