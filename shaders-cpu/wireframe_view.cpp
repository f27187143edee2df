#include <algorithm>
#include <cmath>
#include <limits>

#include "debug_views.hpp"
#include "triangle_barycentrics.hpp"

namespace rasterpipe {

namespace {

// Black lines, or white over dark shading (linear luminance below kDarkLuminance), so that
// every edge shows.
constexpr Vec3f kWireOnLight{0.0f, 0.0f, 0.0f}, kWireOnDark{1.0f, 1.0f, 1.0f};
constexpr float kDarkLuminance = 0.05f;

// Rec. 709 luminance of a linear colour.
float luminance(Vec3f c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace

void WireframeView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    shaded_.shade(batch, out);
    if (!batch.triangle) return;
    Vec3d lambda[kMaxBatchLanes];
    for (int lane = 0; lane < batch.laneCount(); ++lane)
        lambda[lane] = screenBarycentricsAt(*batch.triangle, batch.laneX(lane), batch.laneY(lane));
    for (int quad = 0; quad < batch.quadCount; ++quad) {
        const int first = quad * kQuadLanes;
        // Coarse derivatives over the quad: lane 1 is one pixel right of lane 0, lane 2 one
        // row up (fragment_batch.hpp); fwidth = |∂/∂x| + |∂/∂y|.
        Vec3d fwidth;
        for (std::size_t i = 0; i < 3; ++i)
            fwidth[i] = std::abs(lambda[first + 1][i] - lambda[first][i]) + std::abs(lambda[first + 2][i] - lambda[first][i]);
        for (int lane = first; lane < first + kQuadLanes; ++lane) {
            if (!batch.isLive(lane) || ((out.discardMask >> lane) & 1u)) continue;
            double pixels = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < 3; ++i)
                if (fwidth[i] > 0) pixels = std::min(pixels, lambda[lane][i] / fwidth[i]);
            // Coverage of a line kWireframeWidth wide centred on the edge, ramped over a pixel.
            const float coverage = static_cast<float>(std::clamp(kWireframeWidth * 0.5 + 0.5 - pixels, 0.0, 1.0));
            if (coverage == 0) continue;
            const Vec4f c = out.colorOf(lane);
            const Vec3f wire = luminance(c.xyz()) < kDarkLuminance ? kWireOnDark : kWireOnLight;
            const Vec3f mixed = c.xyz() * (1 - coverage) + wire * coverage;
            out.setColor(lane, Vec4f{mixed, std::max(c.w, coverage)});
        }
    }
}

}  // namespace rasterpipe
