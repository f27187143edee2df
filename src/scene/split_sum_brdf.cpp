// The split-sum table (environment_light.hpp): for the spec's GGX D and height-correlated ν
// (glTF 2.0 B.3.2) and Schlick's Fresnel F = F0 + (1 − F0) w, w = (1 − V·H)⁵ (B.3.4),
//   ∫ F ν D (N·L) dω = F0 · A + B,  A = ∫ (1 − w) ν D (N·L) dω,  B = ∫ w ν D (N·L) dω,
// estimated by importance sampling H by D (N·H): pdf(L) = D (N·H) / (4 V·H), so each sample
// adds 4 ν (N·L) (V·H) / (N·H) times (1 − w) or w.
#include <rasterpipe/scene/environment_light.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "shaders-cpu/metallic_roughness_brdf.hpp"
#include "src/scene/low_discrepancy.hpp"

namespace rasterpipe {

namespace {

constexpr int kTableSize = 32;       // entries along N·V and along roughness
constexpr int kTableSamples = 1024;  // per entry

struct SplitSumTable {
    std::vector<Vec2f> entries;  // [roughness][nDotV]

    SplitSumTable() : entries(static_cast<std::size_t>(kTableSize) * kTableSize) {
        for (int r = 0; r < kTableSize; ++r) {
            float alpha = alphaFromRoughness(static_cast<float>(r) / (kTableSize - 1));
            for (int c = 0; c < kTableSize; ++c) {
                // N·V from just above 0 (grazing) to 1, the entries at the cell ends.
                float nDotV = std::max(static_cast<float>(c) / (kTableSize - 1), 1e-3f);
                Vec3f v{std::sqrt(1 - nDotV * nDotV), 0, nDotV};
                double a = 0, b = 0;
                for (int i = 0; i < kTableSamples; ++i) {
                    Vec3f h = ggxHalfVector(hammersley(i, kTableSamples), alpha);
                    float vDotH = dot(v, h);
                    Vec3f l = h * (2 * vDotH) - v;
                    float nDotL = l.z;
                    if (nDotL <= 0 || vDotH <= 0) continue;
                    double g = 4.0 * smithHeightCorrelatedVisibility(nDotL, nDotV, alpha) * nDotL * vDotH / h.z;
                    double w = fresnelWeight(vDotH);
                    a += (1 - w) * g;
                    b += w * g;
                }
                entries[static_cast<std::size_t>(r) * kTableSize + c] = {static_cast<float>(a / kTableSamples),
                                                                          static_cast<float>(b / kTableSamples)};
            }
        }
    }
};

}  // namespace

Vec2f splitSumBrdf(float nDotV, float roughness) {
    static const SplitSumTable table;  // built once, on first use (thread-safe initialisation)
    float fc = std::clamp(nDotV, 0.0f, 1.0f) * (kTableSize - 1);
    float fr = std::clamp(roughness, 0.0f, 1.0f) * (kTableSize - 1);
    int c0 = std::min(static_cast<int>(fc), kTableSize - 2), r0 = std::min(static_cast<int>(fr), kTableSize - 2);
    float tc = fc - static_cast<float>(c0), tr = fr - static_cast<float>(r0);
    auto at = [&](int r, int c) { return table.entries[static_cast<std::size_t>(r) * kTableSize + c]; };
    Vec2f low = at(r0, c0) * (1 - tc) + at(r0, c0 + 1) * tc;
    Vec2f high = at(r0 + 1, c0) * (1 - tc) + at(r0 + 1, c0 + 1) * tc;
    return low * (1 - tr) + high * tr;
}

}  // namespace rasterpipe
