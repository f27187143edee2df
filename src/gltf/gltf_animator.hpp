// A glTF scene in motion: the SceneAnimation (scene/scene_animation.hpp) of a glTF file —
// its animation channels, node hierarchy, skins and morph targets, read once at load.
//
// pose(scene, t) samples every chosen channel at t (gltf_animation.hpp), replaces the
// animated nodes' translation, rotation, scale and morph weights, composes world TMs through
// the hierarchy (§3.5.3) and then, for each mesh instance the loader made: a plain node gets
// its world TM; a node with morph targets its morphed mesh (weights: the node's, else the
// mesh's, else 0, §3.7.2.2 — or the animated ones); a skinned node its skinned mesh in world
// space (gltf_deformation.hpp). The scene's camera follows its node when it came from the
// file, and so do KHR_lights_punctual lights (a point light's position is its node's origin,
// a directional light shines down its node's −z). A node whose world TM becomes singular
// (scale animated to 0) draws nothing that frame.
// Does not implement: KHR_animation_pointer (animated colours, intensities, cameras'
// projections).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/scene/scene.hpp>
#include <rasterpipe/scene/scene_animation.hpp>

#include "gltf_animation.hpp"
#include "gltf_deformation.hpp"
#include "gltf_node_transform.hpp"

namespace tinygltf {
class Model;
}

namespace rasterpipe::gltf {

// Where a mesh instance of the loader came from: node, mesh and primitive index.
struct InstanceSource {
    int node = -1;
    int mesh = -1;
    int primitive = -1;
};

class GltfAnimator final : public SceneAnimation {
public:
    struct Data;

    GltfAnimator(std::shared_ptr<const Data> data, int cameraNode) : data_(std::move(data)), cameraNode_(cameraNode) {}

    // The same animation with the scene's camera on node `cameraNode` (−1: not animated).
    std::shared_ptr<const GltfAnimator> withCamera(int cameraNode) const {
        return std::make_shared<GltfAnimator>(data_, cameraNode);
    }

    double endTime() const override;
    void pose(Scene& scene, double time) const override;
    // pose() without the camera: the loader uses it before a Scene exists.
    void poseInstances(std::vector<MeshInstance>& instances, double time) const;

private:
    std::shared_ptr<const Data> data_;
    int cameraNode_ = -1;
};

// Null when the file has nothing that moves or deforms (no chosen animation, no skinned or
// morphed instance). `instances` and `sources` are the loader's, in the same order;
// `lightNodes` the node of each of the loader's lights, in order.
std::shared_ptr<const GltfAnimator> buildGltfAnimator(const tinygltf::Model& model,
                                                      const std::vector<MeshInstance>& instances,
                                                      const std::vector<InstanceSource>& sources,
                                                      const std::vector<int>& lightNodes,
                                                      const std::optional<std::string>& animationSelection,
                                                      const std::string& file, std::vector<std::string>& warnings);

}  // namespace rasterpipe::gltf
