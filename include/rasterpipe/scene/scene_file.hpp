// Loading a scene file of either kind by its extension: a JSON scene (.json,
// docs/scene-format.md) or a glTF 2.0 file (.gltf, .glb). Every command that takes a SCENE
// argument loads it through here, so they accept the same files with the same messages.
#pragma once

#include <filesystem>
#include <initializer_list>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

// Throws InputError for an unknown extension, for --scene/--camera given with a JSON scene,
// and for everything the loaders reject.
Scene loadSceneFile(const std::filesystem::path& path, const GltfLoadOptions& gltf = {});

// Case-insensitive: hasExtension("A.GLB", {".glb"}) is true.
bool hasExtension(const std::filesystem::path& path, std::initializer_list<const char*> extensions);

}  // namespace rasterpipe
