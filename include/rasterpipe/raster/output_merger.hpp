// The output merger: depth test, depth write and blending of one shaded fragment into the
// samples it covers. Shared by every back end, so that they agree on these rules.
#pragma once

#include <cstdint>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

namespace rasterpipe {

// Inline: they run for every fragment of every back end.

// Bit s of the returned mask is set for each covered sample s whose depth passes the LESS
// test (or every covered sample when the test is off). Writes nothing.
inline std::uint32_t depthTestSamples(const Framebuffer& target, int x, int y, std::uint32_t coverage,
                                      const float* sampleDepths, const DrawState& state) {
    if (!state.depthTest) return coverage;
    std::uint32_t passed = 0;
    const float* stored = target.depthSamples(x, y);
    for (int s = 0; s < target.samplesPerPixel(); ++s) {
        if ((coverage & (1u << s)) && sampleDepths[s] < stored[s]) passed |= 1u << s;
    }
    return passed;
}

// Writes colour (blended per `state`) and, when enabled, depth to the samples in `mask`.
inline void writeSamples(Framebuffer& target, int x, int y, std::uint32_t mask, const float* sampleDepths,
                         Vec4f color, const DrawState& state) {
    Vec4f* colors = target.colorSamples(x, y);
    float* depths = target.depthSamples(x, y);
    for (int s = 0; s < target.samplesPerPixel(); ++s) {
        if (!(mask & (1u << s))) continue;
        Vec4f& dst = colors[s];
        if (state.blend == BlendMode::AlphaOver) {
            // Straight-alpha "over" (Porter & Duff 1984).
            float a = color.w;
            dst = Vec4f{color.x * a + dst.x * (1 - a), color.y * a + dst.y * (1 - a), color.z * a + dst.z * (1 - a),
                        a + dst.w * (1 - a)};
        } else if (state.blend == BlendMode::Add) {
            dst = dst + color;
        } else {
            dst = color;
        }
        if (state.depthWrite) depths[s] = sampleDepths[s];
    }
}

}  // namespace rasterpipe
