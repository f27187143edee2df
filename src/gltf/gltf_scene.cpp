// Placeholder until the glTF issue lands.
#include <rasterpipe/gltf/gltf_scene.hpp>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe {

Scene loadGltfScene(const std::filesystem::path& path, const GltfLoadOptions&) {
    throw InputError(path.string(), "", "glTF scenes are not supported yet");
}

}  // namespace rasterpipe
