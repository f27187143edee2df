// Loading a scene file of either kind by its extension: a JSON scene (.json,
// docs/scene-format.md) or a glTF 2.0 file (.gltf, .glb), with the command line's image size
// applied. Every command that takes a SCENE argument loads it through here, so they accept
// the same files with the same messages and size the same image the same way.
// Does not implement: the other command-line overrides (--background is render's alone).
#pragma once

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

// --animation N|NAME|all and --time T: which animations play and when the scene is posed.
// A JSON scene's tracks are one animation ("0" or "all"); without --time the scene is as at
// time 0.
struct AnimationChoice {
    std::optional<std::string> animation;
    std::optional<double> time;
};

// Throws InputError for an unknown extension, for --scene/--camera given with a JSON scene,
// for a file larger than gltf.input.maxInputFileBytes (--max-input-size), and for everything
// the loaders reject.
Scene loadSceneFile(const std::filesystem::path& path, const GltfLoadOptions& gltf = {},
                    const AnimationChoice& animation = {});

// --width, --height and --samples as given; absent ones keep the scene's value.
struct ImageSizeOverride {
    std::optional<int> width, height, samples;
};

// The same, then `size` applied: giving only one of width and height keeps the scene's aspect
// ratio, the other rounded to the nearest pixel, at least 1 and at most kMaxImageDimension.
Scene loadSceneFile(const std::filesystem::path& path, const GltfLoadOptions& gltf, const ImageSizeOverride& size,
                    const AnimationChoice& animation = {});

// Case-insensitive: hasExtension("A.GLB", {".glb"}) is true.
bool hasExtension(const std::filesystem::path& path, std::initializer_list<const char*> extensions);

}  // namespace rasterpipe
