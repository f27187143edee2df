#include <rasterpipe/pipeline/primitive_assembly.hpp>

#include <stdexcept>

namespace rasterpipe {

ClipSpaceTriangle assembleClipSpaceTriangle(const ClipSpaceMesh& mesh, const std::vector<std::uint32_t>& indices,
                                            std::size_t triangleIndex) {
    ClipSpaceTriangle t;
    for (int i = 0; i < 3; ++i) {
        std::uint32_t index = indices.at(triangleIndex * 3 + i);
        if (index >= mesh.vertices.size()) throw std::out_of_range("triangle index beyond the vertex count");
        t.vertices[i] = mesh.vertices[index];
    }
    return t;
}

int triangulatePolygon(const ScreenPolygon& polygon, std::array<ScreenTriangle, kMaxPolygonTriangles>& out) {
    int n = 0;
    for (int i = 1; i + 1 < polygon.count; ++i) {
        out[n].vertices = {polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1]};
        ++n;
    }
    return n;
}

Vec3f eyeSpaceFaceNormal(const ClipSpaceTriangle& triangle, bool mirrored) {
    return eyeSpaceFaceNormal(triangle.vertices[0].varyings, triangle.vertices[1].varyings, triangle.vertices[2].varyings,
                              mirrored);
}

Vec3f eyeSpaceFaceNormal(const Varyings& v0, const Varyings& v1, const Varyings& v2, bool mirrored) {
    Vec3f p0 = v0.eyePosition();
    Vec3f p1 = v1.eyePosition();
    Vec3f p2 = v2.eyePosition();
    Vec3f n = normalize(cross(p1 - p0, p2 - p0));
    return mirrored ? -n : n;
}

}  // namespace rasterpipe
