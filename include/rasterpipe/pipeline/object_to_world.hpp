// Stage 1: object → world ("object -> world: often rigid transforms", Parent ch. 2).
//
// Implements: positions by the model TM, normals by its inverse transpose, in double, so a
// scene far from the origin loses nothing here; the float-precision mode (Precision::Float)
// rounds world positions to float on purpose, to show the notes' "miles-to-inches can exceed
// single precision" jitter.
// Does not implement: the node hierarchy itself (scene loaders compose modelToWorld).
#pragma once

#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/mesh.hpp>

namespace rasterpipe {

enum class Precision { Double, Float };

struct WorldSpaceVertex {
    Vec3d position;
    Vec3d normal;  // not normalised (non-uniform scale); zero stays zero
    Vec4f color;
    Vec2f texcoord;
    Vec2f texcoord1;
    // xyz transformed as a direction (by the upper 3×3, not the normal matrix: a tangent lies
    // in the surface), w times the sign of det(modelToWorld), so that B = w · cross(N, T)
    // stays the transformed bitangent under a mirroring transform.
    Vec4f tangent;
};

struct WorldSpaceMesh {
    std::vector<WorldSpaceVertex> vertices;
    // det(modelToWorld) < 0 mirrors the mesh, which reverses its triangles' winding
    // (glTF 2.0 §3.7.4: "the winding order ... must be reversed").
    bool mirrored = false;
};

WorldSpaceMesh transformObjectToWorld(const ObjectSpaceMesh& mesh, const Mat4d& modelToWorld,
                                      Precision precision = Precision::Double);

// What stage 1 derives from the model TM once per mesh, and the stage's arithmetic for one
// vertex: transformObjectToWorld runs it over the mesh, and so does the fused front end
// (src/pipeline/fused_front_end.hpp), so that both compute the same bits.
struct ObjectToWorldTransform {
    Mat4d modelToWorld;
    Mat3d normals;     // the inverse transpose of the upper 3×3 (normals stay perpendicular)
    Mat3d directions;  // the upper 3×3 (tangents lie in the surface)
    bool mirrored = false;
    float handedness = 1;  // −1 when mirrored: glTF's bitangent sign follows the winding
    Precision precision = Precision::Double;

    ObjectToWorldTransform(const Mat4d& modelToWorldTM, Precision vertexPrecision)
        : modelToWorld(modelToWorldTM),
          normals(normalMatrix(modelToWorldTM)),
          directions(modelToWorldTM.upperLeft3x3()),
          mirrored(modelToWorldTM.upperLeft3x3().determinant() < 0),
          handedness(mirrored ? -1.0f : 1.0f),
          precision(vertexPrecision) {}
};

inline WorldSpaceVertex transformVertexToWorld(const ObjectSpaceVertex& v, const ObjectToWorldTransform& t) {
    WorldSpaceVertex w;
    w.position = transformPoint(t.modelToWorld, v.position);
    if (t.precision == Precision::Float) w.position = Vec3d(Vec3f(w.position));
    w.normal = t.normals * v.normal;
    w.color = v.color;
    w.texcoord = v.texcoord;
    w.texcoord1 = v.texcoord1;
    Vec3f tangent = Vec3f(t.directions * Vec3d(v.tangent.xyz()));
    w.tangent = {tangent.x, tangent.y, tangent.z, v.tangent.w * t.handedness};
    return w;
}

}  // namespace rasterpipe
