#include <rasterpipe/pipeline/world_to_eye.hpp>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

EyeSpaceMesh transformWorldToEye(const WorldSpaceMesh& mesh, const Mat4d& worldToEye) {
    const WorldToEyeTransform transform(worldToEye);
    EyeSpaceMesh out;
    out.mirrored = mesh.mirrored;
    out.vertices.resize(mesh.vertices.size());
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) out.vertices[i] = transformVertexToEye(mesh.vertices[i], transform);
    });
    return out;
}

}  // namespace rasterpipe
