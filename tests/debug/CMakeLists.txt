# The pipeline debugger (docs/debugging.md): the tracer's unit tests, golden traces of a
# known pixel and a known triangle, golden stage pictures, the gdb pretty-printers.
rasterpipe_add_unit_test(debug_tests
  SOURCES test_tracer.cpp
  LIBS rasterpipe_debug rasterpipe_scene rasterpipe_pipeline)

# json_diff: exact comparison of two JSON files, for the golden traces and stages.json.
add_executable(json_diff json_diff.cpp)
target_link_libraries(json_diff PRIVATE nlohmann_json::nlohmann_json rasterpipe_warnings)

set(debug_scene scenes/debug/two-triangles.json)
set(expected_dir ${CMAKE_CURRENT_SOURCE_DIR}/expected)

# rasterpipe_debug_golden_trace(NAME ARGS...): `rasterpipe trace ARGS --json` must equal
# tests/debug/expected/NAME.json. The arguments are joined with '|' so that an instance name
# with spaces stays one word.
function(rasterpipe_debug_golden_trace name)
  list(JOIN ARGN "|" joined)
  add_test(NAME trace.golden.${name}
    COMMAND ${CMAKE_COMMAND}
      -DRASTERPIPE=$<TARGET_FILE:rasterpipe> -DJSON_DIFF=$<TARGET_FILE:json_diff>
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DTRACE_ARGS=${joined}"
      -DEXPECTED=${expected_dir}/${name}.json -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/${name}.actual.json
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden_trace.cmake)
  set_tests_properties(trace.golden.${name} PROPERTIES LABELS "cli;golden")
endfunction()

# Pixel (32, 24): 'back' is drawn, 'front' (clipped by the left plane) overwrites it, 'hidden
# behind' fails the depth test. Pixel (42, 17): a back-facing triangle is culled there.
rasterpipe_debug_golden_trace(pixel-32-24 ${debug_scene} --pixel 32,24)
rasterpipe_debug_golden_trace(pixel-42-17 ${debug_scene} --pixel 42,17)
rasterpipe_debug_golden_trace(triangle-front ${debug_scene} --triangle "front (cut by the left plane):0:0")
rasterpipe_debug_golden_trace(triangle-hidden ${debug_scene} --triangle 2:0:0)

# The text report of the same pixel, byte for byte (it prints 6 significant digits, 9 for
# depths), so that the readable format is pinned as well.
add_test(NAME trace.golden.pixel-32-24-text
  COMMAND ${CMAKE_COMMAND}
    -DRASTERPIPE=$<TARGET_FILE:rasterpipe> -DJSON_DIFF=$<TARGET_FILE:json_diff> -DFORMAT=text
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} "-DTRACE_ARGS=${debug_scene}|--pixel|32,24"
    -DEXPECTED=${expected_dir}/pixel-32-24.txt -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/pixel-32-24.actual.txt
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden_trace.cmake)
set_tests_properties(trace.golden.pixel-32-24-text PROPERTIES LABELS "cli;golden")

# `trace` steps through the reference back end; with the tiled one (the default) asked for, it
# renders the frame with it too and says whether the two frames are the same, bit for bit.
# A showcase pixel at 4 samples: MSAA, blending-free, many triangles and tiles.
foreach(target_scene IN ITEMS "${debug_scene}|--pixel|32,24" "scenes/showcase.json|--pixel|400,300|--samples|4")
  string(REPLACE "|" ";" trace_args "${target_scene}")
  list(GET trace_args 0 scene_name)
  get_filename_component(scene_name "${scene_name}" NAME_WE)
  add_test(NAME trace.checks_tiled_backend.${scene_name}
    COMMAND rasterpipe trace ${trace_args} --backend tiled
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(trace.checks_tiled_backend.${scene_name} PROPERTIES LABELS cli
    PASS_REGULAR_EXPRESSION "the tiled back end renders this frame bit-identically \\(checked\\)"
    FAIL_REGULAR_EXPRESSION "DIFFERENTLY")
endforeach()

# The four stage pictures and stages.json of the debug scene at 320x240.
add_test(NAME stages.golden.two-triangles
  COMMAND ${CMAKE_COMMAND}
    -DRASTERPIPE=$<TARGET_FILE:rasterpipe> -DJSON_DIFF=$<TARGET_FILE:json_diff>
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSCENE=${debug_scene} -DNAME=two-triangles
    -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/stages-two-triangles
    -DEXPECTED_JSON=${expected_dir}/stages-two-triangles.json "-DSTAGES_ARGS=--width|320"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden_stages.cmake)
set_tests_properties(stages.golden.two-triangles PROPERTIES LABELS "cli;golden")

# Bad input is exit code 2 with a message naming the option.
foreach(case
    "pixel-outside|--pixel|64,0|is outside the 64x48 image"
    "pixel-malformed|--pixel|3x4|expected X,Y"
    "no-such-instance|--triangle|cube:0:0|no instance is named 'cube'"
    "no-such-triangle|--triangle|back:0:5|has 1 triangles"
    "both-selections|--pixel|1,1|--triangle|0:0:0|give exactly one of")
  string(REPLACE "|" ";" words "${case}")
  list(POP_FRONT words case_name)
  list(POP_BACK words message)
  add_test(NAME trace.bad_input.${case_name}
    COMMAND $<TARGET_FILE:rasterpipe> trace ${debug_scene} ${words}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(trace.bad_input.${case_name} PROPERTIES LABELS cli WILL_FAIL FALSE
    PASS_REGULAR_EXPRESSION "rasterpipe trace: .*${message}")
endforeach()
# A missing output folder is created (tests/cli/hostile_input.sh); a file where it should be is not.
add_test(NAME stages.bad_input.output-is-a-file
  COMMAND $<TARGET_FILE:rasterpipe> stages ${debug_scene} -o ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(stages.bad_input.output-is-a-file PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "CMakeLists.txt: exists and is not a folder")

# The gdb pretty-printers, on a program built without optimisation and with debug info
# (its own copy of the clipping stage, so that the stage's locals are visible).
add_executable(gdb_subject gdb_subject.cpp
  ${PROJECT_SOURCE_DIR}/src/pipeline/clip_to_frustum.cpp
  ${PROJECT_SOURCE_DIR}/src/pipeline/eye_to_clip.cpp)
target_link_libraries(gdb_subject PRIVATE rasterpipe_math TBB::tbb rasterpipe_warnings)
target_include_directories(gdb_subject PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_options(gdb_subject PRIVATE -O0 -g)
# Without gdb the test exits with 77, which ctest reports as skipped (SKIP_RETURN_CODE), after
# saying why; a gdb without Python is reported as skipped through the "SKIPPED:" line.
set(gdb_skip_code 77)
add_test(NAME debug.gdb_pretty_printers
  COMMAND sh -c "command -v gdb >/dev/null || { echo 'SKIPPED: gdb is not installed, so the gdb pretty-printers cannot be tested (apt-get install gdb)'; exit ${gdb_skip_code}; }; exec \"$0\" \"$@\""
    ${CMAKE_COMMAND} -DGDB_SUBJECT=$<TARGET_FILE:gdb_subject> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gdb_test.cmake)
set_tests_properties(debug.gdb_pretty_printers PROPERTIES LABELS unit
  SKIP_RETURN_CODE ${gdb_skip_code} SKIP_REGULAR_EXPRESSION "SKIPPED:")
