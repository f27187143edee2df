#include <algorithm>
#include <limits>

#include <rasterpipe/parallel/parallel_for.hpp>

#include "base_color.hpp"
#include "debug_views.hpp"

namespace rasterpipe {

namespace {

// The display value of the farthest surface: kept apart from a black background.
constexpr double kFarthestDisplay = 0.1;

}  // namespace

VaryingMask DepthView::varyingsRead() const { return materialVaryingsRead(material_) | kEyePositionVaryings; }

void DepthView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f) {
        const float d = -batch.varyings[kVaryingEyePositionZ][lane];
        return Vec4f{d, d, d, 1.0f};
    });
}

void finishDepthView(Framebuffer& framebuffer) {
    const int width = framebuffer.width(), height = framebuffer.height(), samples = framebuffer.samplesPerPixel();
    float nearest = std::numeric_limits<float>::infinity(), farthest = -nearest;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int s = 0; s < samples; ++s) {
                if (framebuffer.depth(x, y, s) >= 1.0f) continue;  // nothing drawn here
                nearest = std::min(nearest, framebuffer.color(x, y, s).x);
                farthest = std::max(farthest, framebuffer.color(x, y, s).x);
            }
        }
    }
    if (!(nearest <= farthest)) return;  // nothing drawn
    const double span = farthest > nearest ? static_cast<double>(farthest) - nearest : 1.0;
    parallelForRange(static_cast<std::size_t>(height), 8, [&](std::size_t begin, std::size_t end) {
        for (std::size_t row = begin; row < end; ++row) {
            const int y = static_cast<int>(row);
            for (int x = 0; x < width; ++x) {
                for (int s = 0; s < samples; ++s) {
                    if (framebuffer.depth(x, y, s) >= 1.0f) continue;
                    Vec4f& c = framebuffer.color(x, y, s);
                    const double t = (c.x - nearest) / span;  // 0 nearest, 1 farthest
                    const float grey = static_cast<float>(1 - t * (1 - kFarthestDisplay));
                    c = Vec4f{linearForDisplay(Vec3f{grey, grey, grey}), 1.0f};
                }
            }
        }
    });
}

}  // namespace rasterpipe
