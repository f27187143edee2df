# Test layout: one folder per area, each with its own CMakeLists.txt.
# Labels: "unit" for library tests, "cli" for command-line contract tests, "golden" for
# golden-image tests (ctest -L golden runs exactly those).
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/GoldenTest.cmake)

# rasterpipe_add_unit_test(NAME SOURCES... LIBS lib...): one GoogleTest binary, its tests
# registered individually with ctest under the label "unit".
function(rasterpipe_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main rasterpipe_warnings)
  target_compile_definitions(${name} PRIVATE
    RASTERPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RASTERPIPE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(math)
add_subdirectory(image)
add_subdirectory(io)
add_subdirectory(pipeline)
add_subdirectory(raster)
add_subdirectory(scene)
add_subdirectory(shading)
add_subdirectory(orientation)
add_subdirectory(animation)
add_subdirectory(compare)
add_subdirectory(gltf)
add_subdirectory(debug)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(packaging)
