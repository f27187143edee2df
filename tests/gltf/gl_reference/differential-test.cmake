# The differential test: the same unlit glTF scene, camera and size drawn by
# `rasterpipe render --samples 1` and by gl_reference on Mesa's llvmpipe; the pictures must
# agree on at least 99.9 % of pixels, a pixel agreeing when every channel differs by at most
# one 8-bit step (|Δ| ≤ 1/255: --fail 0.004 with FAILPERCENT 0.1).
#   cmake -DRASTERPIPE=… -DGL_REFERENCE=… -DSCENE=… -DOUTPUT=DIR/NAME [-DCAMERA=…] -P differential-test.cmake
set(size --width 160 --height 120)
set(camera_args)
if(DEFINED CAMERA)
  set(camera_args --camera ${CAMERA})
endif()
execute_process(COMMAND ${RASTERPIPE} render ${SCENE} -o ${OUTPUT}.rasterpipe.png ${size} --samples 1
                        --background "#202020" ${camera_args} -q
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rasterpipe render failed (${rc})")
endif()
execute_process(COMMAND ${GL_REFERENCE} ${SCENE} -o ${OUTPUT}.llvmpipe.png ${size} --background "#202020" ${camera_args}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gl_reference failed (${rc})")
endif()
execute_process(COMMAND ${RASTERPIPE} compare ${OUTPUT}.rasterpipe.png ${OUTPUT}.llvmpipe.png
                        --fail 0.004 --failpercent 0.1 --warn 0.004 --warnpercent 0.1
                        --side-by-side ${OUTPUT}.side.png
                RESULT_VARIABLE rc)
message(STATUS "rasterpipe: ${OUTPUT}.rasterpipe.png, llvmpipe: ${OUTPUT}.llvmpipe.png, side by side: ${OUTPUT}.side.png")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rasterpipe and llvmpipe disagree on more than 0.1 % of pixels")
endif()
