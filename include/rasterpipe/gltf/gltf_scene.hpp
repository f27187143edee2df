// glTF 2.0 scenes (.gltf with external or embedded data, .glb) through tinygltf.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

struct GltfLoadOptions {
    std::optional<int> sceneIndex;       // --scene N; the file's default scene otherwise
    std::optional<std::string> camera;   // --camera N|NAME; the first camera in node order otherwise
};

// Throws InputError naming the file and the element (`meshes[2].primitives[0]`).
Scene loadGltfScene(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace rasterpipe
