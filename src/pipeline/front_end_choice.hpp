// Which front end renderScene runs: the stepwise one, which hands every vertex to each named
// stage's mesh function and every triangle to clipToFrustum, divideByW and mapNdcToScreen, so
// that a breakpoint on any stage stops for every vertex and triangle (docs/debugging.md); or
// the fused one (fused_front_end.hpp), which computes the same bits faster.
//
// Implements: FrontEnd::Automatic — stepwise when an observer watches (it needs every stage's
// output) or a debugger is attached to the process (Linux: TracerPid in /proc/self/status,
// read at every frame, so attaching to a running `animate` works from its next frame),
// fused otherwise.
// Does not implement: detecting a debugger on other systems (there Automatic means fused
// unless an observer watches; --front-end stepwise asks for it).
#pragma once

#include <rasterpipe/pipeline/render.hpp>

namespace rasterpipe {

bool isDebuggerAttached();

bool runsStepwiseFrontEnd(const RenderOptions& options);

}  // namespace rasterpipe
