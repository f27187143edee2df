#include <rasterpipe/scene/primitives.hpp>

#include <cmath>
#include <numbers>

namespace rasterpipe {

namespace {

void addVertex(ObjectSpaceMesh& mesh, Vec3d position, Vec3d normal, Vec2f texcoord) {
    ObjectSpaceVertex v;
    v.position = position;
    v.normal = normal;
    v.texcoord = texcoord;
    mesh.vertices.push_back(v);
}

void addQuad(ObjectSpaceMesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    // a, b, c, d counter-clockwise seen from the front.
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

ObjectSpaceMesh makeCube() {
    ObjectSpaceMesh mesh;
    mesh.name = "cube";
    // For each face: its normal n and two in-plane axes u, v with u × v = n, so that the
    // corners −u−v, +u−v, +u+v, −u+v run counter-clockwise seen from outside.
    const Vec3d faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& face : faces) {
        Vec3d n = face[0], u = face[1], v = face[2];
        auto base = static_cast<std::uint32_t>(mesh.vertices.size());
        addVertex(mesh, (n - u - v) * 0.5, n, {0, 1});
        addVertex(mesh, (n + u - v) * 0.5, n, {1, 1});
        addVertex(mesh, (n + u + v) * 0.5, n, {1, 0});
        addVertex(mesh, (n - u + v) * 0.5, n, {0, 0});
        addQuad(mesh, base, base + 1, base + 2, base + 3);
    }
    return mesh;
}

ObjectSpaceMesh makeUvSphere(int segments, int rings) {
    ObjectSpaceMesh mesh;
    mesh.name = "sphere";
    const double pi = std::numbers::pi;
    for (int r = 0; r <= rings; ++r) {
        double polar = pi * r / rings;  // 0 at +y
        for (int s = 0; s <= segments; ++s) {
            double azimuth = 2 * pi * s / segments;
            // Azimuth runs from +z towards +x, so that rows of increasing s are
            // counter-clockwise seen from outside when combined as below.
            Vec3d n{std::sin(polar) * std::sin(azimuth), std::cos(polar), std::sin(polar) * std::cos(azimuth)};
            addVertex(mesh, n * 0.5, n,
                      {static_cast<float>(s) / static_cast<float>(segments), static_cast<float>(r) / static_cast<float>(rings)});
        }
    }
    auto at = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            // (r, s) above (r+1, s); seen from outside, s increases to the right.
            if (r != 0) mesh.indices.insert(mesh.indices.end(), {at(r, s), at(r + 1, s), at(r, s + 1)});
            if (r != rings - 1) mesh.indices.insert(mesh.indices.end(), {at(r, s + 1), at(r + 1, s), at(r + 1, s + 1)});
        }
    }
    return mesh;
}

ObjectSpaceMesh makePlane(int subdivisions) {
    ObjectSpaceMesh mesh;
    mesh.name = "plane";
    int n = subdivisions;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            double x = -0.5 + static_cast<double>(i) / n, z = -0.5 + static_cast<double>(j) / n;
            addVertex(mesh, {x, 0, z}, {0, 1, 0}, {static_cast<float>(i) / static_cast<float>(n), static_cast<float>(j) / static_cast<float>(n)});
        }
    }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            // Seen from +y (looking down −y), +x right and +z towards the viewer's bottom:
            // (i, j+1), (i+1, j+1), (i+1, j), (i, j) is counter-clockwise.
            addQuad(mesh, at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), at(i, j));
        }
    }
    return mesh;
}

ObjectSpaceMesh makeTriangle(const std::array<Vec3d, 3>& positions, const std::array<Vec4f, 3>& colors) {
    ObjectSpaceMesh mesh;
    mesh.name = "triangle";
    Vec3d n = normalize(cross(positions[1] - positions[0], positions[2] - positions[0]));
    const Vec2f uvs[3] = {{0, 1}, {1, 1}, {0.5f, 0}};
    for (int i = 0; i < 3; ++i) {
        addVertex(mesh, positions[i], n, uvs[i]);
        mesh.vertices.back().color = colors[i];
    }
    mesh.indices = {0, 1, 2};
    return mesh;
}

}  // namespace rasterpipe
