// A log–log line chart drawn by rasterpipe itself: the series become line meshes in an
// orthographic scene that the renderer draws (pipeline/render.hpp, 4 samples per pixel), the
// labels are the bitmap font's (bitmap_font.hpp). Used by `rasterpipe drift`.
//
// Implements: axes with a grid at every power of ten, tick labels "1e-8", a title, a legend
// with each series' colour. Values ≤ 0 are drawn at the bottom of the chart (log scale).
// Does not implement: linear axes, markers, automatic colours (the caller gives them).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <rasterpipe/image/framebuffer.hpp>

namespace rasterpipe::debug {

struct ChartSeries {
    std::string name;
    std::array<std::uint8_t, 3> rgb;  // sRGB
    std::vector<double> x, y;         // x > 0
};

struct LineChart {
    std::string title, xLabel, yLabel;
    std::vector<ChartSeries> series;
};

Srgb8Image drawLineChart(const LineChart& chart, int width, int height);

}  // namespace rasterpipe::debug
