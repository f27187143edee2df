// Stage 3: eye → clip ("perspective matrix: uses 4th component of homo. coords", Parent ch. 2).
//
// Implements: the projection TM applied to every eye-space vertex; clip w carries −z_eye (or
// 1 for orthographic) so that stage 5 can divide. Also the outcode of a clip-space point
// against the six frustum planes, used by stage 4 for trivial accept and reject.
// Does not implement: user clip planes.
#pragma once

#include <cstdint>
#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/varyings.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>

namespace rasterpipe {

struct ClipSpaceVertex {
    Vec4d position;  // homogeneous clip coordinates (x, y, z, w)
    Varyings varyings;
};

struct ClipSpaceMesh {
    std::vector<ClipSpaceVertex> vertices;
    bool mirrored = false;
};

ClipSpaceMesh projectEyeToClip(const EyeSpaceMesh& mesh, const Mat4d& eyeToClip);

// Stage 3 for one vertex: shared by projectEyeToClip and the fused front end.
inline ClipSpaceVertex projectVertexToClip(const EyeSpaceVertex& e, const Mat4d& eyeToClip) {
    return {eyeToClip * Vec4d(e.position, 1.0), e.varyings};
}

// The six planes of the OpenGL clip volume −w ≤ x, y, z ≤ w, in the order of their outcode
// bits. Each plane is a linear function d(P) that is ≥ 0 inside.
enum FrustumPlane : int {
    kPlaneLeft = 0,    // x + w ≥ 0
    kPlaneRight,       // w − x ≥ 0
    kPlaneBottom,      // y + w ≥ 0
    kPlaneTop,         // w − y ≥ 0
    kPlaneNear,        // z + w ≥ 0 (also removes every point with w ≤ 0 in front of the eye)
    kPlaneFar,         // w − z ≥ 0
    kFrustumPlaneCount
};

const char* frustumPlaneName(int plane);

// Signed distance-like value of `p` against `plane`: ≥ 0 inside.
double planeDistance(const Vec4d& p, int plane);

// Bit i set when `p` is outside plane i (planeDistance < 0). Zero means inside the frustum.
std::uint8_t computeOutcode(const Vec4d& p);

}  // namespace rasterpipe
