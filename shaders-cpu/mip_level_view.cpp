#include <algorithm>
#include <cmath>

#include "base_color.hpp"
#include "debug_views.hpp"

namespace rasterpipe {

namespace {

constexpr Vec3f kLevelColors[] = {
    {1.0f, 0.0f, 0.0f},  // 0: red
    {1.0f, 1.0f, 0.0f},  // 1: yellow
    {0.0f, 1.0f, 0.0f},  // 2: green
    {0.0f, 1.0f, 1.0f},  // 3: cyan
    {0.0f, 0.0f, 1.0f},  // 4: blue
    {1.0f, 0.0f, 1.0f},  // 5: magenta
};
constexpr Vec3f kNoTexture{0.5f, 0.5f, 0.5f};

}  // namespace

Vec3f mipLevelColor(int level) {
    return kLevelColors[static_cast<std::size_t>(level) % std::size(kLevelColors)];
}

VaryingMask MipLevelView::varyingsRead() const { return materialVaryingsRead(material_) | kTexcoordVaryings; }

void MipLevelView::shade(const FragmentBatch& batch, FragmentBatchOutput& out) const {
    const TextureBinding& binding = material_.baseColorTexture;
    shadeLitLanes(material_, batch, out, [&](int lane, Vec4f) {
        if (!binding) return Vec4f{linearForDisplay(kNoTexture), 1.0f};
        Vec2f uv, dx, dy;
        bindingTexcoords(binding, batch.laneInput(lane), uv, dx, dy);
        const int maxLevel = static_cast<int>(binding.texture->levels.size()) - 1;
        const double lambda = std::clamp(textureLevelOfDetailAt(binding, dx, dy, batch.textureLod), 0.0,
                                         static_cast<double>(maxLevel));
        const int lo = static_cast<int>(std::floor(lambda));
        const float t = static_cast<float>(lambda - lo);
        const Vec3f c = mipLevelColor(lo) * (1 - t) + mipLevelColor(std::min(lo + 1, maxLevel)) * t;
        return Vec4f{linearForDisplay(c), 1.0f};
    });
}

}  // namespace rasterpipe
