// The object-space input of the pipeline: a mesh as the scene loaders produce it.
//
// Implements: indexed triangle, line and point lists in object space (glTF strips, fans and
// loops are expanded to lists by the loader, so every stage sees one topology per kind).
// Does not implement: skinning or morph targets (a glTF animator makes a deformed mesh per
// pose instead, src/gltf/gltf_deformation.hpp).
#pragma once

#include <cstddef>

#include <cstdint>
#include <string>
#include <vector>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

enum class Topology { Triangles, Lines, Points };

// Vertices per task when a vertex stage runs in parallel (parallel/parallel_for.hpp): large
// enough that a task outweighs its scheduling, small enough to share a 100 k-vertex mesh.
inline constexpr std::size_t kVerticesPerTask = 4096;

struct ObjectSpaceVertex {
    Vec3d position;
    Vec3d normal;           // may be zero: the shader then uses the face normal
    Vec4f color{1, 1, 1, 1};  // linear-light RGBA (glTF COLOR_0), multiplied with the material
    Vec2f texcoord;          // TEXCOORD_0
    Vec2f texcoord1;         // TEXCOORD_1
    // glTF TANGENT: xyz unit, w = ±1 the bitangent's handedness; all zero when the mesh has
    // none (shaders then derive a per-pixel frame, shaders-cpu/surface_normal.hpp).
    Vec4f tangent{0, 0, 0, 0};
};

struct ObjectSpaceMesh {
    std::string name;
    Topology topology = Topology::Triangles;
    std::vector<ObjectSpaceVertex> vertices;
    // Triangles: 3 indices each, counter-clockwise when seen from the front (glTF, OpenGL).
    // Lines: 2 each. Points: 1 each.
    std::vector<std::uint32_t> indices;
};

}  // namespace rasterpipe
