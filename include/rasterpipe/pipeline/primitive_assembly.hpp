// Primitive assembly around the clipper: gathering a mesh's triangles in clip space, and
// splitting a clipped (convex) screen polygon back into triangles.
//
// Implements: indexed triangle assembly with a bounds check, the fan triangulation of a
// convex polygon (exact for Sutherland–Hodgman output, which is convex), and the eye-space
// face normal used when a mesh has no vertex normals (glTF 2.0 §3.7.2.1: flat normals).
// Does not implement: strips and fans (loaders expand them to lists).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <rasterpipe/pipeline/eye_to_clip.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>

namespace rasterpipe {

struct ScreenTriangle {
    std::array<ScreenVertex, 3> vertices;
    Vec3f faceNormal;          // eye space, unit, pointing to the side that is front-facing
    bool mirrored = false;     // the mesh's model TM has negative determinant
    bool frontFacing = true;   // set by back-face culling (classifyFacing)
    std::uint32_t primitiveIndex = 0;  // which triangle of the mesh it came from
    // Bit i: frustum plane i cut the triangle this piece came from (ClippedPolygon::planesCut),
    // for the `clipped` view (shaders-cpu/clipped_view.cpp); 0 for a triangle drawn whole.
    std::uint8_t planesCut = 0;
};

ClipSpaceTriangle assembleClipSpaceTriangle(const ClipSpaceMesh& mesh, const std::vector<std::uint32_t>& indices,
                                            std::size_t triangleIndex);

inline constexpr int kMaxPolygonTriangles = kMaxClippedVertices - 2;

// Fan triangulation (v0, vi, vi+1). Returns the number of triangles written.
int triangulatePolygon(const ScreenPolygon& polygon, std::array<ScreenTriangle, kMaxPolygonTriangles>& out);

// The geometric normal of an eye-space triangle (v1 − v0) × (v2 − v0), unit length, flipped
// for a mirrored mesh so that it always points out of the counter-clockwise front face.
Vec3f eyeSpaceFaceNormal(const ClipSpaceTriangle& triangle, bool mirrored);
// The same from the three vertices' varyings (their eye positions).
Vec3f eyeSpaceFaceNormal(const Varyings& v0, const Varyings& v1, const Varyings& v2, bool mirrored);

}  // namespace rasterpipe
