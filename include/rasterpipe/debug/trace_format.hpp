// Printing the records of pipeline_tracer.hpp: a readable text report, stage by stage, and
// JSON for machines (`rasterpipe trace --json`, docs/debugging.md describes both).
//
// Numbers in JSON have 9 significant digits (a float's precision; doubles are rounded to it)
// so that the output is stable and golden traces can compare it exactly. The text report
// prints 6 significant digits except where exactness matters (fixed-point edge values are
// integers, depths are printed with 9 digits so that a depth-test tie is visible).
// Does not implement: parsing traces back.
#pragma once

#include <string>

#include <rasterpipe/debug/trace_records.hpp>

namespace rasterpipe::debug {

std::string formatPixelTraceText(const PixelTrace& trace);
std::string formatTriangleTraceText(const TriangleTrace& trace, int maxPixelsListed = 16);

// Pretty-printed with two-space indentation, ending in a newline.
std::string formatPixelTraceJson(const PixelTrace& trace);
std::string formatTriangleTraceJson(const TriangleTrace& trace);

const char* facingName(Facing facing);

}  // namespace rasterpipe::debug
