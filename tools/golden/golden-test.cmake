# The driver behind every golden test and behind tools/update-golden, run as
#   cmake -DGOLDEN_MANIFEST=<build>/golden/<name>.golden.cmake -DGOLDEN_MODE=test -DGOLDEN_BACKEND=tiled|reference -P golden-test.cmake
#   cmake -DGOLDEN_MANIFEST=<build>/golden/<name>.golden.cmake -DGOLDEN_MODE=update -P golden-test.cmake
# The manifest (written by rasterpipe_add_golden_test, cmake/GoldenTest.cmake) fixes the scene,
# the render arguments and the thresholds; both modes render with the same function below, so
# a reference is regenerated with exactly the command its test golden-reference.<name> runs.
#
# test:   render with `--backend GOLDEN_BACKEND` to <build>/golden/<name>.actual.png (tiled, the
#         test golden.<name>) or <name>.reference.actual.png (reference, golden-reference.<name>),
#         compare with tests/golden/<name>.png, write the difference and side-by-side pictures
#         next to it; on failure print the summary and the three paths and exit non-zero. Never
#         touches the reference.
# update: render with `--backend reference` (a reference picture is the reference back end's:
#         the tiled back end is checked against it, never the other way round) to
#         <name>.new.png, say what changed against the current reference (or that it is new)
#         and replace the reference. Only tools/update-golden runs this mode.
cmake_minimum_required(VERSION 3.25)

if(NOT GOLDEN_MANIFEST OR NOT EXISTS "${GOLDEN_MANIFEST}")
  message(FATAL_ERROR "golden-test.cmake: no manifest '${GOLDEN_MANIFEST}' (re-run cmake on the build directory)")
endif()
include("${GOLDEN_MANIFEST}")

if(GOLDEN_MODE STREQUAL "update")
  set(GOLDEN_BACKEND reference)
elseif(NOT GOLDEN_BACKEND STREQUAL "tiled" AND NOT GOLDEN_BACKEND STREQUAL "reference")
  message(FATAL_ERROR "golden-test.cmake: GOLDEN_BACKEND must be tiled or reference, got '${GOLDEN_BACKEND}'")
endif()
# The tiled back end's test keeps the plain names (it is the default back end); the reference
# back end's pictures carry its name, so that both tests of one image can run at once.
if(GOLDEN_BACKEND STREQUAL "tiled")
  set(test_name "golden.${GOLDEN_NAME}")
  set(picture_stem "${GOLDEN_OUTPUT_DIR}/${GOLDEN_NAME}")
else()
  set(test_name "golden-${GOLDEN_BACKEND}.${GOLDEN_NAME}")
  set(picture_stem "${GOLDEN_OUTPUT_DIR}/${GOLDEN_NAME}.${GOLDEN_BACKEND}")
endif()
set(reference "${GOLDEN_SOURCE_DIR}/tests/golden/${GOLDEN_NAME}.png")
set(reference_shown "tests/golden/${GOLDEN_NAME}.png")
set(actual "${picture_stem}.actual.png")
set(diff "${picture_stem}.diff.png")
set(side "${picture_stem}.side.png")
set(candidate "${GOLDEN_OUTPUT_DIR}/${GOLDEN_NAME}.new.png")
file(MAKE_DIRECTORY "${GOLDEN_OUTPUT_DIR}")

# The test's thresholds as `rasterpipe compare` options.
set(threshold_options --fail ${GOLDEN_FAIL} --failpercent ${GOLDEN_FAILPERCENT}
    --hardfail ${GOLDEN_HARDFAIL} --warn ${GOLDEN_WARN} --warnpercent ${GOLDEN_WARNPERCENT})

# Prints the variable `failure` verbatim (CMake re-wraps FATAL_ERROR text, which would break
# the summary line and the paths; and the summary's ';' must not pass through a list) and
# stops with a non-zero exit code.
macro(golden_fail)
  message(NOTICE "${failure}")
  message(FATAL_ERROR "${test_name} failed")
endmacro()

# The one render command (both modes).
function(golden_render output)
  file(REMOVE "${output}")
  set(command "${GOLDEN_RASTERPIPE}" render "${GOLDEN_SOURCE_DIR}/${GOLDEN_SCENE}" -o "${output}"
      ${GOLDEN_RENDER_ARGS} --backend ${GOLDEN_BACKEND})
  execute_process(COMMAND ${command}
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0 OR NOT EXISTS "${output}")
    list(JOIN command " " shown)
    string(CONCAT failure "${test_name}: the render failed (exit ${result}):\n  ${shown}\n${out}${err}")
    golden_fail()
  endif()
endfunction()

if(GOLDEN_MODE STREQUAL "test")
  # Stale pictures from an earlier run must never pass for this run's.
  file(REMOVE "${actual}" "${diff}" "${side}")
  if(NOT EXISTS "${reference}")
    string(CONCAT failure "${test_name}: there is no reference ${reference_shown}.\n"
      "Create it on purpose, look at it, and commit it saying why:\n"
      "  tools/update-golden --build-dir ${GOLDEN_BINARY_DIR} ${GOLDEN_NAME}")
    golden_fail()
  endif()
  golden_render("${actual}")
  execute_process(COMMAND "${GOLDEN_RASTERPIPE}" compare "${actual}" "${reference}"
      ${threshold_options} --diff "${diff}" --side-by-side "${side}"
    RESULT_VARIABLE result OUTPUT_VARIABLE summary ERROR_VARIABLE err)
  string(STRIP "${summary}" summary)
  if(result EQUAL 0)
    message(NOTICE "${test_name}: ${summary}")
    return()
  endif()
  if(result EQUAL 1)
    set(what "the picture differs from ${reference_shown} beyond its thresholds")
  else()
    set(what "the comparison could not be made (exit ${result})")
  endif()
  list(JOIN threshold_options " " thresholds_shown)
  set(backend_hint "")
  if(GOLDEN_BACKEND STREQUAL "tiled")
    set(backend_hint "  If golden-reference.${GOLDEN_NAME} passes, the tiled back end differs from the reference back end: fix the back end, not the reference.\n")
  endif()
  string(CONCAT failure "${test_name}: ${what}\n"
    "  ${summary}${err}\n"
    "  actual:       ${actual}\n"
    "  difference:   ${diff}\n"
    "  side by side: ${side}   (expected | actual | difference)\n"
    "  thresholds: ${thresholds_shown}\n"
    "${backend_hint}"
    "  If the change is intended: tools/update-golden --build-dir ${GOLDEN_BINARY_DIR} ${GOLDEN_NAME}")
  golden_fail()
elseif(GOLDEN_MODE STREQUAL "update")
  golden_render("${candidate}")
  if(NOT EXISTS "${reference}")
    file(MAKE_DIRECTORY "${GOLDEN_SOURCE_DIR}/tests/golden")
    file(COPY_FILE "${candidate}" "${reference}.tmp")
    file(RENAME "${reference}.tmp" "${reference}")
    file(REMOVE "${candidate}")
    message(NOTICE "${GOLDEN_NAME}: new reference ${reference_shown}")
    return()
  endif()
  # Unchanged means every value identical, whatever the test's thresholds are.
  execute_process(COMMAND "${GOLDEN_RASTERPIPE}" compare "${candidate}" "${reference}"
      --fail 0 --warn 0
    RESULT_VARIABLE exact OUTPUT_QUIET ERROR_QUIET)
  if(exact EQUAL 0)
    message(NOTICE "${GOLDEN_NAME}: unchanged (${reference_shown} kept as it is)")
    file(REMOVE "${candidate}")
    return()
  endif()
  execute_process(COMMAND "${GOLDEN_RASTERPIPE}" compare "${candidate}" "${reference}"
      ${threshold_options}
    RESULT_VARIABLE verdict OUTPUT_VARIABLE summary ERROR_VARIABLE err)
  string(STRIP "${summary}${err}" summary)
  if(verdict EQUAL 0)
    set(consequence "within the test's thresholds: the test passed before this update too")
  elseif(verdict EQUAL 1)
    set(consequence "beyond the test's thresholds: the test failed before this update")
  else()
    set(consequence "not comparable with the old reference")
  endif()
  file(COPY_FILE "${candidate}" "${reference}.tmp")
  file(RENAME "${reference}.tmp" "${reference}")
  file(REMOVE "${candidate}")
  message(NOTICE "${GOLDEN_NAME}: updated ${reference_shown} (${consequence})\n"
    "  new vs old: ${summary}")
else()
  message(FATAL_ERROR "golden-test.cmake: GOLDEN_MODE must be test or update, got '${GOLDEN_MODE}'")
endif()
