// What the debugger is asked about, parsed against a scene: `--pixel X,Y` and
// `--triangle MESH:PRIMITIVE:INDEX` (docs/debugging.md), and loading the scene the way
// `rasterpipe render` does.
//
// MESH is an instance name or an instance index (Scene::instances, the order of "objects" in
// a JSON scene). The glTF loader makes one instance per mesh primitive, all with the mesh's
// name, so PRIMITIVE is the position among the instances of that name (a JSON object is a
// single primitive: 0). With an index, PRIMITIVE counts on from the indexed instance through
// the following instances of the same name. INDEX is the triangle in that primitive.
// The name may itself contain ':' (the last two ':' separate the numbers).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::debug {

struct PixelSelection {
    int x = 0, y = 0;
};

struct TriangleSelection {
    std::size_t instanceIndex = 0;
    std::uint32_t triangleIndex = 0;
};

// Throws InputError("", option, problem) for malformed text or a pixel outside the image.
PixelSelection parsePixelSelection(const std::string& option, const std::string& text, const Scene& scene);

// Throws InputError("", option, problem) naming what exists when the selection does not.
TriangleSelection parseTriangleSelection(const std::string& option, const std::string& text, const Scene& scene);

}  // namespace rasterpipe::debug
