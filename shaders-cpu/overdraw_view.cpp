#include <algorithm>
#include <cmath>

#include <rasterpipe/parallel/parallel_for.hpp>

#include "base_color.hpp"
#include "debug_views.hpp"

namespace rasterpipe {

namespace {

// The heat ramp's colours by count, as display values (sRGB-encoded); 8 and more: white.
constexpr Vec3f kHeatRamp[] = {
    {0.0f, 0.0f, 0.0f},   // 0: never drawn (the background is used instead)
    {0.1f, 0.1f, 0.55f},  // 1
    {0.0f, 0.65f, 0.9f},  // 2
    {0.1f, 0.8f, 0.2f},   // 3
    {0.95f, 0.9f, 0.1f},  // 4
    {1.0f, 0.55f, 0.0f},  // 5
    {0.9f, 0.1f, 0.1f},   // 6
    {0.9f, 0.2f, 0.9f},   // 7
    {1.0f, 1.0f, 1.0f},   // 8 and more
};
constexpr int kHeatRampTop = static_cast<int>(std::size(kHeatRamp)) - 1;

}  // namespace

VaryingMask OverdrawView::varyingsRead() const { return materialVaryingsRead(material_); }

void OverdrawView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    shadeLitLanes(material_, batch, out, [&](int, Vec4f) { return Vec4f{1, 0, 0, 0}; });
}

Vec3f overdrawHeatColor(int count) { return linearForDisplay(kHeatRamp[std::clamp(count, 0, kHeatRampTop)]); }

void finishOverdrawView(Framebuffer& framebuffer, Vec4f background) {
    const int width = framebuffer.width(), samples = framebuffer.samplesPerPixel();
    parallelForRange(static_cast<std::size_t>(framebuffer.height()), 8, [&](std::size_t begin, std::size_t end) {
        for (std::size_t row = begin; row < end; ++row) {
            for (int x = 0; x < width; ++x) {
                Vec4f* c = framebuffer.colorSamples(x, static_cast<int>(row));
                for (int s = 0; s < samples; ++s) {
                    // Counts are small integers, exact in float.
                    const int count = static_cast<int>(std::lround(c[s].x));
                    c[s] = count == 0 ? background : Vec4f{overdrawHeatColor(count), 1.0f};
                }
            }
        }
    });
}

}  // namespace rasterpipe
