# ctest driver of the golden traces: runs `rasterpipe trace ... --json -o ACTUAL` in the
# source directory (so the scene path in the output is the relative one) and compares the
# result with the committed EXPECTED file using json_diff (exact numbers, 9 digits).
# -DUPDATE=ON rewrites EXPECTED instead (tests/debug/update-expected, never a test run).
foreach(v RASTERPIPE JSON_DIFF SOURCE_DIR EXPECTED ACTUAL TRACE_ARGS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_golden_trace.cmake: ${v} is not set")
  endif()
endforeach()
string(REPLACE "|" ";" args "${TRACE_ARGS}")
execute_process(COMMAND ${RASTERPIPE} trace ${args} --json -o ${ACTUAL}
  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rasterpipe trace ${args} failed (exit ${rc}): ${err}")
endif()
if(UPDATE)
  file(COPY_FILE ${ACTUAL} ${EXPECTED})
  message(STATUS "updated ${EXPECTED}")
  return()
endif()
if(NOT EXISTS ${EXPECTED})
  message(FATAL_ERROR "no expected trace ${EXPECTED}; create it on purpose with tests/debug/update-expected")
endif()
execute_process(COMMAND ${JSON_DIFF} ${ACTUAL} ${EXPECTED} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the trace differs from ${EXPECTED}:\n${out}actual: ${ACTUAL}")
endif()
