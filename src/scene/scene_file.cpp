#include <rasterpipe/scene/scene_file.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <system_error>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/memory_budget.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/scene/json_scene.hpp>

namespace rasterpipe {

bool hasExtension(const std::filesystem::path& path, std::initializer_list<const char*> extensions) {
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* e : extensions)
        if (ext == e) return true;
    return false;
}

namespace {

// --max-input-size (InputPolicy::maxInputFileBytes), before a byte is read.
void requireInputFileSize(const std::filesystem::path& path, const InputPolicy& policy) {
    if (!policy.maxInputFileBytes) return;
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) return;  // missing or not a file: the loader says so
    if (size > *policy.maxInputFileBytes) {
        throw InputError(path.string(), "", "the file is " + formatBytes(size) + " (" + std::to_string(size) +
                                                " bytes), more than --max-input-size allows (" +
                                                formatBytes(*policy.maxInputFileBytes) + ")");
    }
}

Scene loadUnposed(const std::filesystem::path& path, const GltfLoadOptions& gltf, const AnimationChoice& choice) {
    if (hasExtension(path, {".gltf", ".glb"})) return loadGltfScene(path, gltf, choice.animation);
    if (hasExtension(path, {".json"})) {
        if (gltf.sceneIndex || gltf.camera) throw InputError(path.string(), "", "--scene and --camera are for glTF files");
        // A JSON scene's tracks are one animation.
        if (choice.animation && *choice.animation != "all" && *choice.animation != "0") {
            throw InputError(path.string(), "--animation", "a JSON scene has one animation (its \"animation\" tracks): use 0 or all");
        }
        return loadJsonScene(path, gltf.input);
    }
    throw InputError(path.string(), "", "unknown scene type: expected .json, .gltf or .glb");
}

}  // namespace

Scene loadSceneFile(const std::filesystem::path& path, const GltfLoadOptions& gltf, const AnimationChoice& choice) {
    requireInputFileSize(path, gltf.input);
    Scene scene = loadUnposed(path, gltf, choice);
    // The loaders pose at time 0; --time poses again (a still scene has nothing to pose).
    if (choice.time && scene.animation) scene.animation->pose(scene, *choice.time);
    return scene;
}

Scene loadSceneFile(const std::filesystem::path& path, const GltfLoadOptions& gltf, const ImageSizeOverride& size,
                    const AnimationChoice& choice) {
    Scene scene = loadSceneFile(path, gltf, choice);
    std::optional<int> width = size.width, height = size.height;
    if (width && !height) {
        height = std::max(1, static_cast<int>(std::lround(static_cast<double>(*width) * scene.height / scene.width)));
    } else if (height && !width) {
        width = std::max(1, static_cast<int>(std::lround(static_cast<double>(*height) * scene.width / scene.height)));
    }
    if (width) scene.width = std::min(*width, kMaxImageDimension);
    if (height) scene.height = std::min(*height, kMaxImageDimension);
    if (size.samples) scene.samples = *size.samples;
    return scene;
}

}  // namespace rasterpipe
