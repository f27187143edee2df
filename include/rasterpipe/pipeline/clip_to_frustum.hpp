// Stage 4: explicit frustum clipping in homogeneous clip space ("Clipping: procedure that
// considers view frustum", Parent ch. 2).
//
// Implements: Sutherland–Hodgman clipping of a triangle against all six planes of
// −w ≤ x, y, z ≤ w, in homogeneous coordinates (before the divide, so a vertex behind the
// eye, w ≤ 0, is handled like any other outside vertex); attributes interpolated at each
// crossing with the same parameter as the position (they are linear in clip space).
// Each crossing is computed from the inside vertex towards the outside one, so two triangles
// that share an edge get bit-identical crossing points (no cracks after clipping).
// Every output vertex records its weights relative to the three input vertices and the plane
// that created it, for the debugger and for tests. Lines are clipped parametrically
// (Liang–Barsky in homogeneous form); points are kept or dropped.
// Does not implement: guard-band clipping (the rasterizer never sees a vertex outside the
// viewport, which keeps its fixed-point range small).
#pragma once

#include <array>
#include <cstdint>

#include <rasterpipe/pipeline/eye_to_clip.hpp>

namespace rasterpipe {

// The clip-space coordinates the clipper and the divide compute with safely. Beyond them a
// plane distance, a crossing or 1/w overflows to infinity or NaN, which the rasterizer
// cannot snap to its fixed-point grid (fixed_point.hpp). A primitive with a coordinate that
// is NaN, infinite or larger than kMaxClipCoordinate, or whose kept part has a vertex with
// w < kMinVisibleClipW, is dropped whole (ClippedPolygon::unrepresentable). No projection of
// a real scene comes near either bound: clip coordinates are eye-space distances, and the
// w of a visible point is at least the near distance (eye_to_clip.hpp).
inline constexpr double kMaxClipCoordinate = 1e100;
inline constexpr double kMinVisibleClipW = 1e-100;

// True when every coordinate of `p` is finite and within ±kMaxClipCoordinate.
bool isRepresentableClipPosition(const Vec4d& p);

// A triangle gains at most one vertex per clip plane.
inline constexpr int kMaxClippedVertices = 3 + kFrustumPlaneCount;

struct ClipSpaceTriangle {
    std::array<ClipSpaceVertex, 3> vertices;
};

struct ClippedVertex {
    ClipSpaceVertex vertex;
    Vec3d weights;            // vertex = Σ weights[i] · input vertex i (in clip space)
    int createdByPlane = -1;  // −1 for an input vertex kept as it was
};

struct ClippedPolygon {
    std::array<ClippedVertex, kMaxClippedVertices> vertices;
    int count = 0;                 // 0: clipped away entirely; otherwise ≥ 3
    std::uint8_t planesCut = 0;    // bit i: plane i cut the polygon
    std::uint8_t outcodes[3] = {};  // of the input vertices
    bool triviallyAccepted = false;
    bool triviallyRejected = false;
    bool unrepresentable = false;  // dropped whole: see kMaxClipCoordinate (count is 0)
};

ClippedPolygon clipToFrustum(const ClipSpaceTriangle& triangle);

struct ClipSpaceLine {
    std::array<ClipSpaceVertex, 2> vertices;
};

struct ClippedLine {
    std::array<ClipSpaceVertex, 2> vertices;
    double t0 = 0, t1 = 1;  // the kept part of the input segment
    bool visible = false;
};

ClippedLine clipLineToFrustum(const ClipSpaceLine& line);

// A point survives when it is inside all six planes and representable (kMaxClipCoordinate).
inline bool isPointInsideFrustum(const ClipSpaceVertex& point) {
    return isRepresentableClipPosition(point.position) && computeOutcode(point.position) == 0 &&
           point.position.w >= kMinVisibleClipW;
}

}  // namespace rasterpipe
