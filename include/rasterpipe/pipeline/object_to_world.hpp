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

}  // namespace rasterpipe
