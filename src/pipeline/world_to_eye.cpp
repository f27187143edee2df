#include <rasterpipe/pipeline/world_to_eye.hpp>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

namespace {

EyeSpaceVertex makeEyeVertex(Vec3d eyePosition, Vec3d eyeNormal, Vec4f color, Vec2f texcoord, Vec2f texcoord1) {
    EyeSpaceVertex e;
    e.position = eyePosition;
    e.varyings.setColor(color);
    e.varyings.setTexcoord(texcoord);
    e.varyings.setTexcoord1(texcoord1);
    e.varyings.setNormal(Vec3f(normalize(eyeNormal)));
    e.varyings.setEyePosition(Vec3f(eyePosition));
    return e;
}

}  // namespace

EyeSpaceMesh transformWorldToEye(const WorldSpaceMesh& mesh, const Mat4d& worldToEye) {
    EyeSpaceMesh out;
    out.mirrored = mesh.mirrored;
    Mat3d normals = normalMatrix(worldToEye);
    out.vertices.resize(mesh.vertices.size());
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const WorldSpaceVertex& w = mesh.vertices[i];
            out.vertices[i] = makeEyeVertex(transformPoint(worldToEye, w.position), normals * w.normal, w.color,
                                            w.texcoord, w.texcoord1);
        }
    });
    return out;
}

}  // namespace rasterpipe
