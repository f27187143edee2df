// The barycentric coordinates of a batch's lanes in the triangle being drawn
// (FragmentBatch::triangle), for the shaders that need to know where in the triangle a
// fragment lies: the wireframe view (distance to the edges) and Gouraud shading (blending
// the vertices' lighting).
//
// Implements: the screen-space (linear) barycentrics λ of a lane's pixel centre with respect
// to the triangle's vertices as projected (not snapped, like the attribute planes of
// triangle_setup.hpp), and the perspective-correct weights qᵢ = (λᵢ/wᵢ) / Σ λⱼ/wⱼ
// (Heckbert & Moreton 1991) that interpolate a vertex value as the varyings are.
// Does not implement: the rasterizer's own interpolation (fragment_quad.hpp; the varyings a
// batch carries are computed there, bit-exactly, and these weights agree with them only up to
// rounding).
#pragma once

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/fragment_batch.hpp>

namespace rasterpipe {

// λ at the centre of pixel (x, y); (⅓, ⅓, ⅓) for a triangle of zero area.
Vec3d screenBarycentricsAt(const ScreenTriangle& triangle, int x, int y);

// The perspective-correct weights of the vertices at pixel (x, y).
Vec3d perspectiveWeightsAt(const ScreenTriangle& triangle, int x, int y);

}  // namespace rasterpipe
