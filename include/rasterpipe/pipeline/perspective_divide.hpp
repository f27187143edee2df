// Stage 5: the perspective divide, clip → NDC ("perspective divide", Parent ch. 2).
//
// Implements: (x, y, z) / w for every vertex of a clipped polygon, keeping 1/w, which the
// rasterizer needs for perspective-correct interpolation (attributes are affine in screen
// space only after division by w; 1/w is affine in screen space).
// Does not implement: anything for w ≤ 0, which cannot reach this stage: the near plane of
// stage 4 has removed it.
#pragma once

#include <array>

#include <rasterpipe/pipeline/clip_to_frustum.hpp>

namespace rasterpipe {

struct NdcVertex {
    Vec3d ndc;          // in [−1, 1]³ up to rounding
    double inverseW = 1;
    Varyings varyings;  // unchanged; the rasterizer divides them by w itself
};

struct NdcPolygon {
    std::array<NdcVertex, kMaxClippedVertices> vertices;
    int count = 0;
};

NdcPolygon divideByW(const ClippedPolygon& polygon);

// Stage 5 for one vertex (w > 0): shared by divideByW and the fused front end.
inline NdcVertex divideVertexByW(const ClipSpaceVertex& v) {
    const double inverseW = 1.0 / v.position.w;
    return {v.position.xyz() * inverseW, inverseW, v.varyings};
}

}  // namespace rasterpipe
