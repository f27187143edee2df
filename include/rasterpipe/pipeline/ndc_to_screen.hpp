// Stage 6: NDC → screen ("image -> screen: 2D map to screen coordinates", Parent ch. 2).
//
// Implements: the viewport TM (math/transforms.hpp viewport()): x to [0, width], y to
// [height, 0] so row 0 is the top of the image, depth z to [0, 1]. Pixel (i, j) has its
// centre at (i + 0.5, j + 0.5), as in OpenGL and Direct3D 10+.
// Does not implement: depth-range remapping other than [0, 1].
#pragma once

#include <array>

#include <rasterpipe/pipeline/perspective_divide.hpp>

namespace rasterpipe {

struct Viewport {
    int width = 0;
    int height = 0;
};

struct ScreenVertex {
    Vec2d position;      // pixels, row 0 at the top
    double depth = 0;    // [0, 1], 0 at the near plane
    double inverseW = 1;
    Varyings varyings;
};

struct ScreenPolygon {
    std::array<ScreenVertex, kMaxClippedVertices> vertices;
    int count = 0;
};

ScreenPolygon mapNdcToScreen(const NdcPolygon& polygon, const Viewport& viewport);

ScreenVertex mapNdcVertexToScreen(const NdcVertex& vertex, const Viewport& viewport);

// The viewport TM of `viewport`, and stage 6 for one vertex with it: mapNdcVertexToScreen is
// this with the TM made per call; the fused front end makes it once per frame.
Mat4d screenTransform(const Viewport& viewport);
inline ScreenVertex mapNdcVertexToScreen(const NdcVertex& vertex, const Mat4d& toScreen) {
    const Vec3d s = transformPoint(toScreen, vertex.ndc);
    return {{s.x, s.y}, s.z, vertex.inverseW, vertex.varyings};
}

}  // namespace rasterpipe
