// Lines and points, drawn one fragment at a time in submission order. Shared by every back
// end: they are a small part of any scene, and one definition keeps the back ends agreeing.
#include <rasterpipe/raster/line_point_rasterizer.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/fragment_quad.hpp>
#include <rasterpipe/raster/output_merger.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

namespace rasterpipe {

namespace {

// The pixel column and row a point of a line or a point primitive falls in. On a pixel
// boundary it takes the pixel with the smaller GL window coordinate, as llvmpipe does (found
// by comparing with it: points and vertical lines on x = k go to column k − 1, horizontal
// lines on y = k to the row below, GL's lower window row): ⌈x⌉ − 1 and ⌊y⌋ (y down).
int pixelColumnOf(double x) { return static_cast<int>(std::ceil(x)) - 1; }
int pixelRowOf(double y) { return static_cast<int>(std::floor(y)); }

// A position on the 1/256-pixel grid that triangles are snapped to (fixed_point.hpp).
Vec2d snappedPosition(Vec2d p) {
    FixedPoint2 q = snapToSubpixelGrid(p);
    return {static_cast<double>(q.x) / kSubpixelScale, static_cast<double>(q.y) / kSubpixelScale};
}

// Shades and merges a fragment that covers every sample of pixel (x, y) at one depth.
void mergeWholePixel(Framebuffer& target, int x, int y, double depth, const Varyings& varyings,
                     const DrawState& state, RasterStatistics& stats) {
    if (x < 0 || y < 0 || x >= target.width() || y >= target.height()) return;
    float sampleDepths[kMaxSamplesPerPixel];
    std::fill(sampleDepths, sampleDepths + kMaxSamplesPerPixel, static_cast<float>(std::clamp(depth, 0.0, 1.0)));
    std::uint32_t coverage = (1u << target.samplesPerPixel()) - 1u;
    stats.samplesCovered += static_cast<std::uint64_t>(target.samplesPerPixel());
    std::uint32_t passed = depthTestSamples(target, x, y, coverage, sampleDepths, state);
    if (passed == 0) {
        ++stats.fragmentsDepthRejected;
        return;
    }
    FragmentBatch batch;
    setSingleFragment(batch, x, y, varyings, varyings.normal(), state.textureLod);
    FragmentBatchOutput shaded;
    shaded.discardMask = 0;
    state.shader->shade(batch, shaded);
    FragmentOutput out = shaded.laneOutput(0);
    ++stats.fragmentsShaded;
    if (out.discard) {
        ++stats.fragmentsDiscarded;
        return;
    }
    stats.samplesPassedDepth += static_cast<std::uint64_t>(std::popcount(passed));
    writeSamples(target, x, y, passed, sampleDepths, out.color, state);
}

// Perspective-correct blend of the two end points at parameter t along the screen segment.
Varyings blendLineVaryings(const ScreenLine& line, double t, double& depth) {
    const ScreenVertex& a = line.vertices[0];
    const ScreenVertex& b = line.vertices[1];
    depth = a.depth + (b.depth - a.depth) * t;
    double qa = (1 - t) * a.inverseW, qb = t * b.inverseW;
    double tCorrected = qb / (qa + qb);
    return lerpVaryings(a.varyings, b.varyings, tCorrected);
}

}  // namespace

RasterStatistics rasterizeLines(std::span<const ScreenLine> lines, const DrawState& state,
                                             Framebuffer& target) {
    RasterStatistics stats;
    for (const ScreenLine& line : lines) {
        // Endpoints on the triangles' 1/256-pixel grid, as GL implementations snap them: a
        // line computed to lie on a pixel boundary (y = 13.9999997) then lies exactly on it,
        // and the rule below decides, not the rounding.
        Vec2d a = snappedPosition(line.vertices[0].position), b = snappedPosition(line.vertices[1].position);
        Vec2d d = b - a;
        bool xMajor = std::abs(d.x) >= std::abs(d.y);
        double major0 = xMajor ? a.x : a.y, major1 = xMajor ? b.x : b.y;
        double length = major1 - major0;
        if (length == 0) continue;
        // Pixel centres c + 0.5 with major0 ≤ c + 0.5 < major1 (or the reverse direction).
        double lo = std::min(major0, major1), hi = std::max(major0, major1);
        int first = static_cast<int>(std::ceil(lo - 0.5));
        int last = static_cast<int>(std::ceil(hi - 0.5)) - 1;
        for (int i = first; i <= last; ++i) {
            double t = (i + 0.5 - major0) / length;
            double minor = xMajor ? a.y + d.y * t : a.x + d.x * t;
            int j = xMajor ? pixelRowOf(minor) : pixelColumnOf(minor);
            double depth = 0;
            Varyings v = blendLineVaryings(line, t, depth);
            if (xMajor) {
                mergeWholePixel(target, i, j, depth, v, state, stats);
            } else {
                mergeWholePixel(target, j, i, depth, v, state, stats);
            }
        }
    }
    return stats;
}

RasterStatistics rasterizePoints(std::span<const ScreenVertex> points, const DrawState& state,
                                              Framebuffer& target) {
    RasterStatistics stats;
    for (const ScreenVertex& p : points) {
        Vec2d q = snappedPosition(p.position);  // as for lines
        mergeWholePixel(target, pixelColumnOf(q.x), pixelRowOf(q.y),
                        p.depth, p.varyings, state, stats);
    }
    return stats;
}

RasterStatistics RasterBackend::drawLines(std::span<const ScreenLine> lines, const DrawState& state,
                                          Framebuffer& target) {
    return rasterizeLines(lines, state, target);
}

RasterStatistics RasterBackend::drawPoints(std::span<const ScreenVertex> points, const DrawState& state,
                                           Framebuffer& target) {
    return rasterizePoints(points, state, target);
}

}  // namespace rasterpipe
