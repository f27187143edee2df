#include <rasterpipe/pipeline/world_to_eye.hpp>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

namespace {

EyeSpaceVertex makeEyeVertex(Vec3d eyePosition, Vec3d eyeNormal, Vec4f color, Vec2f texcoord, Vec2f texcoord1,
                             Vec3d eyeTangent, float tangentW) {
    EyeSpaceVertex e;
    e.position = eyePosition;
    e.varyings.setColor(color);
    e.varyings.setTexcoord(texcoord);
    e.varyings.setTexcoord1(texcoord1);
    e.varyings.setNormal(Vec3f(normalize(eyeNormal)));
    e.varyings.setEyePosition(Vec3f(eyePosition));
    // A zero tangent (none in the mesh) stays zero, w = 0 included.
    double tangentLength = length(eyeTangent);
    Vec3f t = tangentLength > 0 ? Vec3f(eyeTangent / tangentLength) : Vec3f{0, 0, 0};
    e.varyings.setTangent({t.x, t.y, t.z, tangentLength > 0 ? tangentW : 0.0f});
    return e;
}

}  // namespace

EyeSpaceMesh transformWorldToEye(const WorldSpaceMesh& mesh, const Mat4d& worldToEye) {
    EyeSpaceMesh out;
    out.mirrored = mesh.mirrored;
    Mat3d normals = normalMatrix(worldToEye);
    const Mat3d directions = worldToEye.upperLeft3x3();
    const float handedness = directions.determinant() < 0 ? -1.0f : 1.0f;
    out.vertices.resize(mesh.vertices.size());
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const WorldSpaceVertex& w = mesh.vertices[i];
            out.vertices[i] = makeEyeVertex(transformPoint(worldToEye, w.position), normals * w.normal, w.color,
                                            w.texcoord, w.texcoord1, directions * Vec3d(w.tangent.xyz()),
                                            w.tangent.w * handedness);
        }
    });
    return out;
}

}  // namespace rasterpipe
