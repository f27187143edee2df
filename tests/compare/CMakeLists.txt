# Tests of rasterpipe_compare (label unit) and of `rasterpipe compare` (label cli).
rasterpipe_add_unit_test(compare_tests
  SOURCES test_thresholds.cpp test_image_comparison.cpp test_ssim.cpp test_base64.cpp test_pictures.cpp
    test_folder_comparison.cpp
  LIBS rasterpipe_compare)

# The command-line contract, run against the built tool.
add_executable(compare_cli_tests test_compare_cli.cpp)
target_link_libraries(compare_cli_tests PRIVATE rasterpipe_compare GTest::gtest GTest::gtest_main rasterpipe_warnings)
target_compile_definitions(compare_cli_tests PRIVATE
  RASTERPIPE_CLI="$<TARGET_FILE:rasterpipe>" RASTERPIPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(compare_cli_tests rasterpipe)
gtest_discover_tests(compare_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# The HTML report in a real headless browser; skipped (not passed) when chromium is absent.
add_executable(compare_report_in_chromium report_in_chromium.cpp)
target_link_libraries(compare_report_in_chromium PRIVATE OpenImageIO::OpenImageIO rasterpipe_warnings)
target_compile_definitions(compare_report_in_chromium PRIVATE
  RASTERPIPE_CLI="$<TARGET_FILE:rasterpipe>" RASTERPIPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(compare_report_in_chromium rasterpipe)
add_test(NAME compare.report_in_chromium COMMAND compare_report_in_chromium)
set_tests_properties(compare.report_in_chromium PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 300)

# The golden-test workflow (tools/golden/golden-test.cmake, tools/update-golden) end to end,
# with a stand-in renderer.
add_executable(compare_golden_harness golden_harness.cpp)
target_link_libraries(compare_golden_harness PRIVATE OpenImageIO::OpenImageIO rasterpipe_warnings)
target_compile_definitions(compare_golden_harness PRIVATE RASTERPIPE_CLI="$<TARGET_FILE:rasterpipe>"
  RASTERPIPE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../.." RASTERPIPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(compare_golden_harness rasterpipe)
add_test(NAME compare.golden_harness COMMAND compare_golden_harness)
set_tests_properties(compare.golden_harness PROPERTIES LABELS cli TIMEOUT 300)
