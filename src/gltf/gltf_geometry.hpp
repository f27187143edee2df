// glTF 2.0 mesh primitives (§3.7.2) → ObjectSpaceMesh.
//
// Implements: attributes POSITION, NORMAL, COLOR_0 (VEC3 or VEC4), TEXCOORD_0, TEXCOORD_1 in
// any component type (KHR_mesh_quantization's integer and normalized ones included), indexed
// and non-indexed drawing, and the expansion of every topology to lists (§3.7.2.1):
// TRIANGLE_STRIP and TRIANGLE_FAN to triangles with the spec's vertex order, LINE_STRIP and
// LINE_LOOP to line segments. Checks: equal attribute counts, index < vertex count, index
// counts that fit the mode.
// Does not implement: morph targets, skinning (JOINTS_n / WEIGHTS_n are ignored), TANGENT.
#pragma once

#include <memory>
#include <string>

#include <rasterpipe/pipeline/mesh.hpp>

namespace tinygltf {
class Model;
struct Primitive;
}

namespace rasterpipe::gltf {

// `place` is "meshes[m].primitives[p]". Returns null (and adds a warning) for a primitive
// without POSITION, which the spec says is not rendered.
std::shared_ptr<ObjectSpaceMesh> readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                               const std::string& file, const std::string& place, std::string& warning);

}  // namespace rasterpipe::gltf
