// Stage 2: world → eye ("world -> eye: rigid transforms", Parent ch. 2).
//
// Implements: the view TM (the inverse of the camera's world transform) applied in double;
// eye space is camera-relative, so after this stage coordinates are small again even when
// the scene sits 1e7 units from the world origin, and narrowing to float later is safe.
// Normals go to eye space too (lighting is done there) and are normalised here.
// Does not implement: per-vertex lighting (lighting is per fragment, in shaders-cpu/).
#pragma once

#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/varyings.hpp>

namespace rasterpipe {

struct EyeSpaceVertex {
    Vec3d position;      // the camera at the origin looking down −z
    Varyings varyings;   // colour, texcoords, eye-space normal and position
};

struct EyeSpaceMesh {
    std::vector<EyeSpaceVertex> vertices;
    bool mirrored = false;
};

EyeSpaceMesh transformWorldToEye(const WorldSpaceMesh& mesh, const Mat4d& worldToEye);

// What stage 2 derives from the viewing TM once, and the stage's arithmetic for one vertex:
// shared by transformWorldToEye and the fused front end (src/pipeline/fused_front_end.hpp).
struct WorldToEyeTransform {
    Mat4d worldToEye;
    Mat3d normals;
    Mat3d directions;
    float handedness = 1;  // −1 when the viewing TM mirrors (a left-handed scene)

    explicit WorldToEyeTransform(const Mat4d& worldToEyeTM)
        : worldToEye(worldToEyeTM),
          normals(normalMatrix(worldToEyeTM)),
          directions(worldToEyeTM.upperLeft3x3()),
          handedness(worldToEyeTM.upperLeft3x3().determinant() < 0 ? -1.0f : 1.0f) {}
};

inline EyeSpaceVertex transformVertexToEye(const WorldSpaceVertex& w, const WorldToEyeTransform& t) {
    EyeSpaceVertex e;
    e.position = transformPoint(t.worldToEye, w.position);
    e.varyings.setColor(w.color);
    e.varyings.setTexcoord(w.texcoord);
    e.varyings.setTexcoord1(w.texcoord1);
    e.varyings.setNormal(Vec3f(normalize(t.normals * w.normal)));
    e.varyings.setEyePosition(Vec3f(e.position));
    // A zero tangent (none in the mesh) stays zero, w = 0 included.
    const Vec3d eyeTangent = t.directions * Vec3d(w.tangent.xyz());
    const double tangentLength = length(eyeTangent);
    Vec3f tangent = tangentLength > 0 ? Vec3f(eyeTangent / tangentLength) : Vec3f{0, 0, 0};
    e.varyings.setTangent({tangent.x, tangent.y, tangent.z, tangentLength > 0 ? w.tangent.w * t.handedness : 0.0f});
    return e;
}

}  // namespace rasterpipe
