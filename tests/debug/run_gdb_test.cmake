# The gdb pretty-printer test: runs gdb in batch mode on gdb_subject with gdb_printers.gdb
# and checks that every printer printed what it must. A missing gdb is caught before this
# script by the test's shell wrapper (exit 77, SKIP_RETURN_CODE); here, when gdb or its Python
# is missing, it prints "SKIPPED: <why>", which the test's SKIP_REGULAR_EXPRESSION reports as
# skipped (CMake 3.25 has no cmake_language(EXIT) to return an exit code from a script).
foreach(v GDB_SUBJECT SOURCE_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_gdb_test.cmake: ${v} is not set")
  endif()
endforeach()
find_program(GDB gdb)
if(NOT GDB)
  message("SKIPPED: gdb is not installed, so the gdb pretty-printers cannot be tested (apt-get install gdb)")
  return()
endif()
execute_process(COMMAND ${GDB} -batch -nx -ex "python import gdb.printing" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 0)
  message("SKIPPED: ${GDB} has no Python, so the pretty-printers cannot be loaded")
  return()
endif()
execute_process(COMMAND ${GDB} -batch -nx -x ${SOURCE_DIR}/tests/debug/gdb_printers.gdb ${GDB_SUBJECT}
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
set(all "${out}\n${err}")
# What a user must see, as written in docs/debugging.md.
set(expectations
  "rasterpipe pretty-printers loaded"
  "Breakpoint 1, rasterpipe::clipToFrustum"
  "==stage-arguments=="
  "ClipSpaceTriangle"
  "v0 = clip \\(-3, 0, 0, 1\\) outside: left"
  "v1 = clip \\(0.5, -0.5, 0, 1\\) outside: none"
  "= \\(1.5, -2, 0.25\\)"
  "Mat4 \\(rows\\)"
  "row 0 = \\[2 +0 +0 +1\\]"
  "row 1 = \\[0 +2 +0 +2\\]"
  "row 3 = \\[0 +0 +0 +1\\]"
  "= \\[0.5, \\(0.5, -0.5, 0.5\\)\\]"
  "Value returned is .* = ClippedPolygon: 4 vertices, cut by left; input outside: v0 left, v1 none, v2 none"
  "ClippedPolygon: 4 vertices, cut by left"
  "p0 = \\(-1, -0.285714286, 0, 1\\) = 0.428571429·v0 \\+ 0.571428571·v1 \\+ 0·v2 \\(new, on the left plane\\)"
  "p3 = \\(-1, 0.285714286, 0, 1\\) = 0.428571429·v0 \\+ 0·v1 \\+ 0.571428571·v2 \\(new, on the left plane\\)"
  "==stage-records=="
  "TriangleJourney: triangle 7 of instance 0 'gdb subject', ClippedPolygon: 4 vertices, cut by left"
  "TracedFragment \\(journey 0, piece 0\\): written to 4 of 4 covered samples; coverage 0xf, passed depth 0xf"
  "= {x = 1.5, y = -2, z = 0.25}")
set(missing "")
foreach(expected IN LISTS expectations)
  if(NOT all MATCHES "${expected}")
    string(APPEND missing "  missing: ${expected}\n")
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "gdb output lacks what the printers must show:\n${missing}--- gdb output ---\n${all}")
endif()
message(STATUS "gdb printed every value as expected")
