// Checks of a glTF file's JSON made before tinygltf reads it, so that what tinygltf would
// read, decode or allocate on the file's word is vetted first (docs/reliability.md).
//
// Implements: the nesting limit (io/json_nesting.hpp); asset.version and asset.minVersion
// (glTF 2.0 §3.3 "Asset": the major version must be 2, and minVersion must not ask for more
// than the 2.0 rasterpipe implements); every buffer and image URI: data: URIs parsed and
// validated (base64, media type: application/octet-stream or application/gltf-buffer for
// buffers, image/png or image/jpeg for images, and for images the bytes' signature), other
// URIs resolved under the confinement rule (io/file_confinement.hpp); buffers' byteLength
// charged to the memory budget before tinygltf allocates them.
// Does not implement: the checks tinygltf makes itself (JSON syntax, required properties),
// or those made while reading accessors and meshes (gltf_accessor.hpp, gltf_geometry.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include <rasterpipe/io/input_policy.hpp>

namespace rasterpipe::gltf {

// Throws InputError naming the file and the element (`images[2].uri`) for anything refused.
void checkGltfDocument(std::string_view json, const std::filesystem::path& path, const InputPolicy& policy);

}  // namespace rasterpipe::gltf
