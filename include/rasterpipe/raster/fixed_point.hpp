// Fixed-point screen coordinates for the rasterizer.
//
// Vertices are snapped to a grid of 1/2^kSubpixelBits pixel, as GPUs do (Direct3D 11
// requires at least 8 bits), so that edge functions are exact integers: the same edge gives
// the same value from both triangles that share it, which is what makes the top-left rule
// watertight. With images up to kMaxImageDimension pixels, coordinates fit in 23 bits and
// edge-function products in 47 bits of an int64.
#pragma once

#include <cmath>
#include <cstdint>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelScale = std::int64_t{1} << kSubpixelBits;  // 256 steps per pixel
inline constexpr std::int64_t kSubpixelHalf = kSubpixelScale / 2;                 // the pixel centre
inline constexpr int kMaxImageDimension = 16384;

struct FixedPoint2 {
    std::int64_t x = 0, y = 0;
};

// Round to nearest, ties away from zero (llround): the snap is symmetric about 0.
inline FixedPoint2 snapToSubpixelGrid(Vec2d p) {
    return {std::llround(p.x * static_cast<double>(kSubpixelScale)), std::llround(p.y * static_cast<double>(kSubpixelScale))};
}

// The edge function of the directed edge a → b at p (Pineda 1988): twice the signed area of
// (a, b, p). In screen space (y down) it is positive when p is to the right of a → b as
// displayed, i.e. inside a triangle whose vertices run clockwise on screen.
inline std::int64_t edgeFunction(FixedPoint2 a, FixedPoint2 b, FixedPoint2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Twice the signed area of (v0, v1, v2) in screen coordinates (y down): > 0 when the
// vertices run clockwise as displayed. The y flip of the viewport changes the numbers, not
// the picture: a triangle counter-clockwise in NDC (y up) is counter-clockwise as displayed
// too, and has a negative area here.
inline std::int64_t signedDoubleArea(FixedPoint2 v0, FixedPoint2 v1, FixedPoint2 v2) {
    return edgeFunction(v0, v1, v2);
}

}  // namespace rasterpipe
