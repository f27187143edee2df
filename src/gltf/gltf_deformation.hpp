// Skins and morph targets of glTF 2.0 (§3.7.2.2 "Morph Targets", §3.7.3 "Skins"): what a
// primitive needs to be deformed, read once at load, and the deformation itself, applied
// at every pose.
//
// Implements:
//  * readSkin: joints and inverseBindMatrices (MAT4 FLOAT, at least one per joint; identity
//    matrices when absent, §3.7.3.1).
//  * readPrimitiveDeformation: the primitive's morph targets (POSITION, NORMAL and TANGENT
//    displacements, VEC3) and every JOINTS_n / WEIGHTS_n set (§3.7.3.3: n = 0, 1, …, each
//    VEC4, joints unsigned byte/short, weights float or normalized unsigned byte/short).
//  * deformPrimitive: morph first, then skin (§3.7.2.2, §3.7.3.3):
//        p = p₀ + Σₖ wₖ ΔPₖ,   n = n₀ + Σₖ wₖ ΔNₖ,
//        M = Σᵢ weightᵢ · jointMatrix[jointᵢ],  jointMatrix[j] = world(joint j) · IBMⱼ,
//        p' = M p,  n' = normalize((M₃ₓ₃)⁻ᵀ n),  t' = normalize(M₃ₓ₃ t) (tangent xyz, w kept).
//    The skinned result is in world space: the skinned mesh node's own transform is ignored
//    (§3.7.3.3: "the transform of the skinned mesh node MUST be ignored").
// TANGENT displacements move the tangent's xyz, its w (handedness) stays. Non-finite values
// in any of these accessors are an InputError (a deformation cannot drop a vertex).
// Does not implement: renormalizing weights that do not sum to 1 (they are used as given).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/mesh.hpp>

namespace tinygltf {
class Model;
struct Primitive;
}

namespace rasterpipe::gltf {

struct Skin {
    std::vector<int> joints;          // node indices
    std::vector<Mat4d> inverseBind;   // one per joint
};

struct PrimitiveDeformation {
    std::size_t vertexCount = 0;
    // Per target, per vertex (empty when the target does not displace that attribute).
    std::vector<std::vector<Vec3d>> positionDeltas, normalDeltas, tangentDeltas;
    // 4 × sets influences per vertex: joint index into the skin's joint list and its weight.
    std::size_t influencesPerVertex = 0;
    std::vector<std::uint32_t> joints;
    std::vector<double> weights;

    std::size_t targetCount() const { return positionDeltas.size(); }
    bool isSkinned() const { return influencesPerVertex > 0; }
};

Skin readSkin(const tinygltf::Model& model, int skinIndex, const std::string& file);

// `jointCount` is the node's skin's joint count (0 when the node has no skin: JOINTS_n are
// then not read). Throws InputError naming `place` ("meshes[m].primitives[p]").
PrimitiveDeformation readPrimitiveDeformation(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                              std::size_t vertexCount, std::size_t jointCount,
                                              const std::string& file, const std::string& place);

// `morphWeights` has targetCount() entries; `jointMatrices` is empty for an unskinned
// primitive, else one per joint of its skin.
std::shared_ptr<const ObjectSpaceMesh> deformPrimitive(const ObjectSpaceMesh& rest, const PrimitiveDeformation& deformation,
                                                       const std::vector<double>& morphWeights,
                                                       const std::vector<Mat4d>& jointMatrices);

}  // namespace rasterpipe::gltf
