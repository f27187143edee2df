// glTF 2.0 scenes (.gltf with external or embedded data, .glb) through tinygltf.
//
// Implements: the default scene or a chosen one; the node hierarchy with TRS and matrix nodes
// composed in double (§3.5); meshes with every primitive mode, indexed or not, every
// component type, sparse accessors, interleaved views (gltf_geometry, gltf_accessor); cameras
// exactly as §3.10.3 defines their matrices, perspective (infinite when zfar is absent) and
// orthographic; materials (gltf_materials.hpp) with textures decoded by OpenImageIO;
// KHR_materials_unlit, KHR_texture_transform, KHR_lights_punctual (spot lights as point
// lights), KHR_materials_emissive_strength, KHR_mesh_quantization. An automatic camera when
// the scene has none (frameBoundingSphere).
// Animations (§3.11), skins (§3.7.3) and morph targets (§3.7.2.2): src/gltf/gltf_animator.hpp;
// the loaded instances are posed at time 0 of the chosen animations.
// Does not implement: PBR metallic-roughness, normal and
// occlusion maps (read and ignored: docs/scene-format.md says what happens to each), and any
// extension listed in extensionsRequired other than those above (an error).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/io/input_policy.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

namespace gltf {
class GltfAnimator;
}

struct GltfLoadOptions {
    std::optional<int> sceneIndex;       // --scene N; the file's default scene otherwise
    std::optional<std::string> camera;   // --camera N|NAME; the first camera in node order otherwise
    InputPolicy input{};                 // --allow-outside, --max-memory (docs/reliability.md)
};

// A camera as a node of the scene instantiates it.
struct GltfCameraInstance {
    int cameraIndex = -1;   // cameras[i]
    std::string name;       // the camera's name, else its node's
    std::string nodeName;
    int node = -1;          // nodes[i] that holds it (an animation may move it)
    Camera camera;          // cameraToWorld with any node scale removed (§3.10.1)
};

// What one glTF scene holds, in the file's own (right-handed, metre) world space.
struct GltfContent {
    std::vector<MeshInstance> instances;
    std::vector<Light> lights;                   // KHR_lights_punctual
    std::vector<GltfCameraInstance> cameras;     // in node order (depth first, children in order)
    std::vector<std::string> warnings;           // "FILE: PLACE: PROBLEM" lines
    // Null when nothing moves or deforms; else what poses the instances (in this order).
    std::shared_ptr<const gltf::GltfAnimator> animator;
};

// Loads the scene `sceneIndex` (the default scene when absent). Throws InputError naming
// the file and the element (`meshes[2].primitives[0]`); never reads outside a buffer, and
// reads only the files `input` allows (docs/reliability.md, "Confinement"). `animation`: as
// for loadGltfScene.
GltfContent loadGltfContent(const std::filesystem::path& path, std::optional<int> sceneIndex = std::nullopt,
                            const InputPolicy& input = {}, const std::optional<std::string>& animation = std::nullopt);

// Throws InputError naming the file and the element (`meshes[2].primitives[0]`).
// `animation`: --animation N|NAME|all, the animations to play (all when absent); the scene
// is posed at time 0 and Scene::animation poses it at any other.
Scene loadGltfScene(const std::filesystem::path& path, const GltfLoadOptions& options = {},
                    const std::optional<std::string>& animation = std::nullopt);

// The automatic camera (docs/scene-format.md, "Automatic camera"): perspective, 40° vertical
// field of view, looking down −z from the +z side of the bounding sphere of every vertex,
// +y up, at the distance where the sphere just fits the smaller field of view.
Camera frameBoundingSphere(const std::vector<MeshInstance>& instances, double aspect);

}  // namespace rasterpipe
