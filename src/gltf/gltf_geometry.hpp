// glTF 2.0 mesh primitives (§3.7.2) → ObjectSpaceMesh.
//
// Implements: attributes POSITION, NORMAL, COLOR_0 (VEC3 or VEC4), TEXCOORD_0, TEXCOORD_1 in
// any component type (KHR_mesh_quantization's integer and normalized ones included), indexed
// and non-indexed drawing, and the expansion of every topology to lists (§3.7.2.1):
// TRIANGLE_STRIP and TRIANGLE_FAN to triangles with the spec's vertex order, LINE_STRIP and
// LINE_LOOP to line segments. Checks: equal attribute counts, index < vertex count, index
// counts that fit the mode; memory charged to the budget before the mesh is built. Vertices
// with a non-finite (NaN, infinite) POSITION, NORMAL, COLOR_0 or TEXCOORD value are dropped
// with every triangle, line or point that uses them, counted in a NonFiniteTally
// (docs/reliability.md, "Non-finite numbers"). Every attribute that is not read gets a warning.
// Does not implement: morph targets and skinning (JOINTS_n / WEIGHTS_n and targets are read
// by gltf_deformation.hpp and applied per pose).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <rasterpipe/io/input_policy.hpp>
#include <rasterpipe/pipeline/mesh.hpp>

namespace tinygltf {
class Model;
struct Primitive;
}

namespace rasterpipe::gltf {

// What a file's non-finite attribute values cost it: reported once per file.
struct NonFiniteTally {
    std::size_t vertices = 0;    // vertices dropped
    std::size_t primitives = 0;  // triangles, lines and points dropped with them
    std::string first;           // where the first one was: "meshes[0].primitives[0].attributes.NORMAL[3]"

    // "FILE: N vertices hold non-finite values …" (call when vertices > 0).
    std::string warning(const std::string& file) const;
};

// `place` is "meshes[m].primitives[p]". Returns null (and adds a warning) for a primitive
// without POSITION, which the spec says is not rendered. Warnings are "FILE: PLACE: PROBLEM".
std::shared_ptr<ObjectSpaceMesh> readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                               const std::string& file, const std::string& place, const InputPolicy& input,
                                               std::vector<std::string>& warnings, NonFiniteTally& nonFinite);

}  // namespace rasterpipe::gltf
