# The walkthrough of docs/debugging.md as a gdb script: render the debug scene under gdb and
# stop at every stage of the first triangle that reaches the clipper and the rasterizer.
#   gdb -q -x tools/gdb/walkthrough.gdb build/debug/src/cli/rasterpipe
# (from the repository root, with the debug preset built: cmake --preset debug && cmake --build build/debug)
set pagination off
set confirm off
source tools/gdb/rasterpipe_printers.py
set args render scenes/debug/two-triangles.json -o /tmp/walkthrough.png
break rasterpipe::transformObjectToWorld
break rasterpipe::transformWorldToEye
break rasterpipe::projectEyeToClip
break rasterpipe::clipToFrustum
break rasterpipe::divideByW
break rasterpipe::mapNdcToScreen
break rasterpipe::setupTriangle
break rasterpipe::depthTestSamples
run
echo \n--- 1 object -> world: the instance's mesh and its model TM\n
print mesh.vertices[0].position
print modelToWorld
finish
continue
echo \n--- 2 world -> eye\n
print mesh.vertices[0].position
print worldToEye
finish
continue
echo \n--- 3 eye -> clip\n
print eyeToClip
finish
continue
echo \n--- 4 clipping, triangle 0 of 'back'\n
print triangle
finish
continue
echo \n--- 5 the divide\n
print polygon
finish
continue
echo \n--- 6 the viewport map\n
print viewport
finish
continue
echo \n--- 7 triangle setup\n
print triangle.vertices
finish
continue
echo \n--- 8 the depth test at the first covered pixel\n
print x
print y
print/x coverage
print sampleDepths[1]
print target.depth(x, y, 1)
finish
delete
continue
