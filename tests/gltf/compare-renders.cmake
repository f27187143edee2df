# Renders two scenes with `rasterpipe render` and compares the pictures with `rasterpipe
# compare`: they must agree (EXPECT same) or must not (EXPECT different).
#   cmake -DRASTERPIPE=… -DA=scene -DB=scene -DOUTPUT=DIR/NAME -DEXPECT=same|different
#         -DRENDER_ARGS="a;b" -DCOMPARE_ARGS="--fail;0.004;…" -P compare-renders.cmake
foreach(side A B)
  execute_process(COMMAND ${RASTERPIPE} render ${${side}} -o ${OUTPUT}.${side}.png ${RENDER_ARGS} -q RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "rasterpipe render ${${side}} failed (${rc})")
  endif()
endforeach()
execute_process(COMMAND ${RASTERPIPE} compare ${OUTPUT}.A.png ${OUTPUT}.B.png ${COMPARE_ARGS}
                        --side-by-side ${OUTPUT}.side.png RESULT_VARIABLE rc)
if(EXPECT STREQUAL "same" AND NOT rc EQUAL 0)
  message(FATAL_ERROR "the pictures differ (${OUTPUT}.side.png)")
elseif(EXPECT STREQUAL "different" AND NOT rc EQUAL 1)
  message(FATAL_ERROR "the pictures were expected to differ beyond the thresholds (compare exit ${rc})")
endif()
