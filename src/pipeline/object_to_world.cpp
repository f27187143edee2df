#include <rasterpipe/pipeline/object_to_world.hpp>

namespace rasterpipe {

WorldSpaceMesh transformObjectToWorld(const ObjectSpaceMesh& mesh, const Mat4d& modelToWorld, Precision precision) {
    WorldSpaceMesh out;
    out.mirrored = modelToWorld.upperLeft3x3().determinant() < 0;
    Mat3d normals = normalMatrix(modelToWorld);
    out.vertices.reserve(mesh.vertices.size());
    for (const ObjectSpaceVertex& v : mesh.vertices) {
        WorldSpaceVertex w;
        w.position = transformPoint(modelToWorld, v.position);
        if (precision == Precision::Float) w.position = Vec3d(Vec3f(w.position));
        w.normal = normals * v.normal;
        w.color = v.color;
        w.texcoord = v.texcoord;
        w.texcoord1 = v.texcoord1;
        out.vertices.push_back(w);
    }
    return out;
}

}  // namespace rasterpipe
