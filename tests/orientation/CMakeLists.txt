# Orientation (issue 3): the library's unit tests, and the `rasterpipe orient` contract tests,
# which run the built tool (label "cli").
rasterpipe_add_unit_test(orientation_tests
  SOURCES
    test_quaternion.cpp
    test_angles.cpp
    test_conversions.cpp
    test_gimbal_lock.cpp
    test_orthonormalize.cpp
    test_drift.cpp
    test_interpolation.cpp
    test_representation_lerp.cpp
    test_spec.cpp
  LIBS rasterpipe_orientation)

add_executable(orient_cli_tests test_orient_cli.cpp)
target_link_libraries(orient_cli_tests PRIVATE
  rasterpipe_orientation nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main rasterpipe_warnings)
target_compile_definitions(orient_cli_tests PRIVATE
  RASTERPIPE_EXECUTABLE="$<TARGET_FILE:rasterpipe>"
  RASTERPIPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(orient_cli_tests rasterpipe)
gtest_discover_tests(orient_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
