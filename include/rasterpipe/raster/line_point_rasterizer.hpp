// Lines and points (RasterBackend::drawLines, drawPoints), one fragment at a time, in
// submission order: the rules written in raster_backend.hpp, shared by every back end.
//
// Implements: one-pixel-wide lines (for each pixel centre crossed along the major axis, the
// pixel whose centre is nearest the line along the minor axis, half-open at the end point),
// points of size 1, end points snapped to the triangles' sub-pixel grid.
// Does not implement: wide lines, smooth lines, point sprites, line stipple.
#pragma once

#include <span>

#include <rasterpipe/raster/raster_backend.hpp>

namespace rasterpipe {

RasterStatistics rasterizeLines(std::span<const ScreenLine> lines, const DrawState& state, Framebuffer& target);

RasterStatistics rasterizePoints(std::span<const ScreenVertex> points, const DrawState& state, Framebuffer& target);

}  // namespace rasterpipe
