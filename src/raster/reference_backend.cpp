// The reference back end: one triangle at a time, every pixel of its bounding box, every
// sample of each pixel tested with exact integer edge functions. Slow on purpose: it is
// the definition the other back ends are checked against, and easy to step through.
#include <rasterpipe/raster/stage_clock.hpp>
#include <rasterpipe/raster/raster_backend.hpp>

#include <algorithm>
#include <cmath>

#include <rasterpipe/raster/fragment_quad.hpp>
#include <rasterpipe/raster/output_merger.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe {

namespace {

class ReferenceBackend final : public RasterBackend {
public:
    const char* name() const override { return "reference"; }

    RasterStatistics drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState& state,
                                   Framebuffer& target) override {
        RasterStatistics stats;
        auto start = StageClock::now();
        for (const ScreenTriangle& t : triangles) drawTriangle(t, state, target, stats);
        if (state.measureTimes) stats.times.rasterMs += millisecondsSince(start);
        return stats;
    }


private:
    void drawTriangle(const ScreenTriangle& triangle, const DrawState& state, Framebuffer& target,
                      RasterStatistics& stats);
};

void ReferenceBackend::drawTriangle(const ScreenTriangle& triangle, const DrawState& state, Framebuffer& target,
                                    RasterStatistics& stats) {
    auto setupStart = StageClock::now();
    TriangleSetup setup = setupTriangle(triangle);
    if (state.measureTimes) stats.times.setupMs += millisecondsSince(setupStart);
    if (setup.doubleArea == 0) return;
    ++stats.trianglesRasterized;
    const auto pattern = samplePattern(target.samplesPerPixel());
    const int samples = static_cast<int>(pattern.size());
    int x0 = std::max(setup.minX, 0), x1 = std::min(setup.maxX, target.width() - 1);
    int y0 = std::max(setup.minY, 0), y1 = std::min(setup.maxY, target.height() - 1);
    float sampleDepths[kMaxSamplesPerPixel];
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            std::uint32_t coverage = 0;
            for (int s = 0; s < samples; ++s) {
                FixedPoint2 p = samplePosition(x, y, pattern[s].x, pattern[s].y);
                if (!coversPoint(setup, p)) continue;
                coverage |= 1u << s;
                sampleDepths[s] = static_cast<float>(interpolateDepth(setup, barycentricAt(setup, p)));
            }
            if (coverage == 0) continue;
            stats.samplesCovered += static_cast<std::uint64_t>(std::popcount(coverage));
            std::uint32_t passed = depthTestSamples(target, x, y, coverage, sampleDepths, state);
            if (passed == 0) {
                ++stats.fragmentsDepthRejected;
                continue;
            }

            // Shade once per pixel at its centre (fragment_quad.hpp).
            auto shadeStart = StageClock::now();
            FragmentOutput out = shadeFragment(*state.shader, setup, triangle, x, y, state.textureLod, target.height());
            if (state.measureTimes) stats.times.shadeMs += millisecondsSince(shadeStart);
            ++stats.fragmentsShaded;
            if (out.discard) {
                ++stats.fragmentsDiscarded;
                continue;
            }
            stats.samplesPassedDepth += static_cast<std::uint64_t>(std::popcount(passed));
            writeSamples(target, x, y, passed, sampleDepths, out.color, state);
        }
    }
}

}  // namespace

std::unique_ptr<RasterBackend> makeReferenceBackend() { return std::make_unique<ReferenceBackend>(); }

}  // namespace rasterpipe
