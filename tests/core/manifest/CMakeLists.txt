find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_manifest
  manifest_errors_test.cpp
  manifest_parse_test.cpp
  config_schema_test.cpp
  check_schema_test.cpp
  suggest_test.cpp
  manifest_docs_test.cpp
  manifest_robustness_test.cpp)
target_link_libraries(test_manifest PRIVATE sfc::manifest GTest::gtest_main)
target_compile_definitions(test_manifest PRIVATE SFC_MANIFEST_DOC="${PROJECT_SOURCE_DIR}/docs/manifest.md")
gtest_discover_tests(test_manifest TEST_PREFIX "manifest." PROPERTIES LABELS manifest)
# A second label through the directory: gtest_discover_tests splits a list-valued LABELS into
# separate properties. `runtime` selects the host's tests (the ThreadSanitizer preset runs them).
set_property(DIRECTORY APPEND PROPERTY LABELS runtime)
