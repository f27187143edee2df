#include <rasterpipe/raster/output_merger.hpp>

namespace rasterpipe {

std::uint32_t depthTestSamples(const Framebuffer& target, int x, int y, std::uint32_t coverage,
                               const float* sampleDepths, const DrawState& state) {
    if (!state.depthTest) return coverage;
    std::uint32_t passed = 0;
    for (int s = 0; s < target.samplesPerPixel(); ++s) {
        if ((coverage & (1u << s)) && sampleDepths[s] < target.depth(x, y, s)) passed |= 1u << s;
    }
    return passed;
}

void writeSamples(Framebuffer& target, int x, int y, std::uint32_t mask, const float* sampleDepths, Vec4f color,
                  const DrawState& state) {
    for (int s = 0; s < target.samplesPerPixel(); ++s) {
        if (!(mask & (1u << s))) continue;
        Vec4f& dst = target.color(x, y, s);
        if (state.blend == BlendMode::AlphaOver) {
            float a = color.w;
            dst = Vec4f{color.x * a + dst.x * (1 - a), color.y * a + dst.y * (1 - a), color.z * a + dst.z * (1 - a),
                        a + dst.w * (1 - a)};
        } else {
            dst = color;
        }
        if (state.depthWrite) target.depth(x, y, s) = sampleDepths[s];
    }
}

}  // namespace rasterpipe
