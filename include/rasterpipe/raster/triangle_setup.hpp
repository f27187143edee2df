// Triangle setup for the edge-function rasterizer: snapping, orientation, edge functions,
// the top-left fill rule, and the interpolation of depth and attributes.
//
// Implements:
// - vertices snapped to 1/256 pixel (fixed_point.hpp), edge functions exact in int64;
// - the top-left rule of Direct3D 10+ and OpenGL (D3D11 functional specification, "Triangle Rasterization Rules"): a sample
//   exactly on an edge belongs to the triangle only if that edge is a top edge (horizontal,
//   interior below) or a left edge; so triangles that share an edge never both cover, and
//   never both miss, a sample on it;
// - screen-linear depth (NDC z is affine in screen space), from the snapped vertices like
//   coverage, so that depth and coverage agree along every edge;
// - perspective-correct attributes a = Σ λᵢ aᵢ/wᵢ / Σ λᵢ /wᵢ (Heckbert & Moreton 1991), with λᵢ
//   the screen barycentrics of the vertices as projected, before snapping: the snap moves a
//   vertex by up to 1/512 pixel, and a texture 1000 texels across would shift by up to two
//   texels if the attributes followed it. GL implementations do the same (Mesa llvmpipe's
//   triangle setup computes its attribute planes from the float positions).
// Does not implement: traversal (reference_backend.cpp walks the bounding box; a tiled or
// SIMD back end reuses this setup and walks differently).
#pragma once

#include <array>
#include <cstdint>

#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/pipeline/varyings.hpp>

namespace rasterpipe {

struct EdgeFunction {
    std::int64_t stepX = 0;  // change of the edge function per subpixel step in x
    std::int64_t stepY = 0;  // … and in y
    std::int64_t bias = 0;   // 0 for a top or left edge, −1 otherwise (the fill rule)
    FixedPoint2 origin;      // a point on the edge
    bool topLeft = false;

    std::int64_t evaluate(FixedPoint2 p) const { return stepX * (p.x - origin.x) + stepY * (p.y - origin.y); }
};

struct TriangleSetup {
    std::array<ScreenVertex, 3> vertices;  // in rasterization order (clockwise on screen)
    std::array<FixedPoint2, 3> snapped;
    std::array<int, 3> originalIndex{0, 1, 2};  // vertices[i] is input vertex originalIndex[i]
    // edges[i] is opposite vertex i, so edges[i].evaluate(p) / doubleArea = λᵢ.
    std::array<EdgeFunction, 3> edges;
    std::int64_t doubleArea = 0;  // > 0 after orientation; 0 means degenerate
    // Pixel bounding box of the snapped triangle, inclusive, before scissoring.
    int minX = 0, minY = 0, maxX = -1, maxY = -1;
    // The attribute barycentrics (of the unsnapped vertices) as planes over the screen,
    // relative to vertices[0]: λ0 = 1 + dLambda0 · (p − v0), λ1 = dLambda1 · (p − v0).
    // Not valid when the unsnapped triangle is degenerate (attributePlanesValid false).
    Vec2d attributeOrigin, dLambda0, dLambda1;
    bool attributePlanesValid = false;
};

// Returns a setup with doubleArea == 0 for a triangle that is degenerate after snapping.
TriangleSetup setupTriangle(const ScreenTriangle& triangle);

// The fixed-point position of sample `offset` (1/16 pixel units) in pixel (x, y).
FixedPoint2 samplePosition(int x, int y, int offsetX16, int offsetY16);

// The fill-rule coverage test of a point.
bool coversPoint(const TriangleSetup& setup, FixedPoint2 p);

// Screen barycentrics (λ0, λ1, λ2) at a fixed-point position (not limited to the inside).
Vec3d barycentricAt(const TriangleSetup& setup, FixedPoint2 p);

// Depth at screen barycentrics λ (screen-linear), clamped to [0, 1].
double interpolateDepth(const TriangleSetup& setup, const Vec3d& lambda);

// Barycentrics for attribute interpolation at pixel position p (pixels, not snapped): those
// of the vertices as projected; a triangle that is degenerate there, but not once snapped,
// falls back to the snapped barycentrics.
Vec3d attributeBarycentricsAt(const TriangleSetup& setup, Vec2d p);

// Perspective-correct varyings at screen barycentrics λ.
Varyings interpolateVaryings(const TriangleSetup& setup, const Vec3d& lambda);

// Perspective-correct TEXCOORD_0 and TEXCOORD_1 at λ (cheaper than all the varyings; used
// for the screen-space derivatives).
void interpolateTexcoords(const TriangleSetup& setup, const Vec3d& lambda, Vec2f& texcoord0, Vec2f& texcoord1);

}  // namespace rasterpipe
