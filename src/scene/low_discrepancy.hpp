// The sample points of the environment prefiltering and the split-sum table: the Hammersley
// point set and GGX importance sampling of the half vector (Walter et al. 2007, eq. 35–36).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

// Point i of the n-point Hammersley set in [0, 1)²: (i / n, radical inverse of i in base 2).
inline Vec2f hammersley(int i, int n) {
    std::uint32_t bits = static_cast<std::uint32_t>(i);
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return {static_cast<float>(i) / static_cast<float>(n), static_cast<float>(bits) * 2.3283064365386963e-10f};
}

// A half vector distributed by D(h) (h·n) for GGX of `alpha`, in the frame where n = +z.
inline Vec3f ggxHalfVector(Vec2f xi, float alpha) {
    float a2 = alpha * alpha;
    float cosTheta = std::sqrt((1 - xi.x) / (1 + (a2 - 1) * xi.x));
    float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
    float phi = 2 * std::numbers::pi_v<float> * xi.y;
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

}  // namespace rasterpipe
