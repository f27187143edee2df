#include <rasterpipe/pipeline/object_to_world.hpp>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

WorldSpaceMesh transformObjectToWorld(const ObjectSpaceMesh& mesh, const Mat4d& modelToWorld, Precision precision) {
    WorldSpaceMesh out;
    out.mirrored = modelToWorld.upperLeft3x3().determinant() < 0;
    Mat3d normals = normalMatrix(modelToWorld);
    const Mat3d directions = modelToWorld.upperLeft3x3();
    const float handedness = out.mirrored ? -1.0f : 1.0f;
    out.vertices.resize(mesh.vertices.size());
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const ObjectSpaceVertex& v = mesh.vertices[i];
            WorldSpaceVertex& w = out.vertices[i];
            w.position = transformPoint(modelToWorld, v.position);
            if (precision == Precision::Float) w.position = Vec3d(Vec3f(w.position));
            w.normal = normals * v.normal;
            w.color = v.color;
            w.texcoord = v.texcoord;
            w.texcoord1 = v.texcoord1;
            Vec3f t = Vec3f(directions * Vec3d(v.tangent.xyz()));
            w.tangent = {t.x, t.y, t.z, v.tangent.w * handedness};
        }
    });
    return out;
}

}  // namespace rasterpipe
