// The pipeline's guard against non-finite numbers (docs/reliability.md, "Non-finite
// numbers"): the loaders drop vertices whose attributes are NaN or infinite, but finite
// values can still overflow on the way (a position of 1e308 scaled by 10, a normal matrix of
// a nearly singular transform), and a NaN that reaches the rasterizer would poison coverage,
// depth and colour. The front end drops every triangle, line or point with such a vertex
// before clipping, and after the divide checks the screen positions and depths it computed.
//
// Implements: branch-free checks (x · 0 is 0 for every finite x and NaN otherwise, so one sum
// says whether all were finite), cheap beside the clipping they precede.
// Does not implement: repairing values; anything inside the rasterizer (src/raster/ sees only
// finite input).
#pragma once

#include <rasterpipe/pipeline/eye_to_clip.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>

namespace rasterpipe {

// True when the position and every varying of `v` are finite.
inline bool isFiniteVertex(const ClipSpaceVertex& v) {
    double sum = v.position.x * 0.0 + v.position.y * 0.0 + v.position.z * 0.0 + v.position.w * 0.0;
    float varyings = 0.0f;
    for (float value : v.varyings.values) varyings += value * 0.0f;
    return sum == 0.0 && varyings == 0.0f;
}

// True when the screen position, depth and 1/w of `v` are finite (its varyings are blends of
// checked ones).
inline bool isFiniteScreenVertex(const ScreenVertex& v) {
    return v.position.x * 0.0 + v.position.y * 0.0 + v.depth * 0.0 + v.inverseW * 0.0 == 0.0;
}

}  // namespace rasterpipe
