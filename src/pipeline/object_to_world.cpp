#include <rasterpipe/pipeline/object_to_world.hpp>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

WorldSpaceMesh transformObjectToWorld(const ObjectSpaceMesh& mesh, const Mat4d& modelToWorld, Precision precision) {
    const ObjectToWorldTransform transform(modelToWorld, precision);
    WorldSpaceMesh out;
    out.mirrored = transform.mirrored;
    out.vertices.resize(mesh.vertices.size());
    parallelForRange(mesh.vertices.size(), kVerticesPerTask, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) out.vertices[i] = transformVertexToWorld(mesh.vertices[i], transform);
    });
    return out;
}

}  // namespace rasterpipe
