// Reading a glTF file, and every file it names, under the command's InputPolicy
// (docs/reliability.md, "Confinement" and "Limits"): the file itself is read here, never by
// tinygltf's own file functions, and tinygltf's file callbacks (FsCallbacks) are replaced by
// ones that resolve every path it asks for relative to the glTF file and refuse whatever the
// confinement rule forbids. tinygltf's defaults would join paths itself, search the current
// directory too and expand `~` and `$VARIABLES` with wordexp(3).
//
// Implements: the size check before reading (--max-memory), the .glb container checks
// (glTF 2.0 §4.4: magic, version 2, total length, the JSON chunk), the callbacks, and
// keeping the first refusal until tinygltf has returned (no exception crosses its frames).
// Does not implement: writing (the write callback refuses), the checks of the JSON itself
// (gltf_document_checks.hpp).
#pragma once

#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <rasterpipe/io/input_policy.hpp>

namespace tinygltf {
class TinyGLTF;
}

namespace rasterpipe::gltf {

struct GltfSource {
    std::vector<unsigned char> bytes;  // the whole file
    bool binary = false;               // a .glb container
    std::string_view json;             // the JSON: the whole .gltf, or the .glb's JSON chunk
};

// Reads `path` (a .glb when its extension says so). Throws InputError for a missing,
// unreadable or oversized file and for a .glb whose container is not version 2 or is
// truncated; `warnings` gets "FILE: PROBLEM" lines for what can be read anyway.
GltfSource readGltfSource(const std::filesystem::path& path, const InputPolicy& policy, std::vector<std::string>& warnings);

class GltfFileAccess {
public:
    GltfFileAccess(std::filesystem::path gltfFile, const InputPolicy& policy) : gltfFile_(std::move(gltfFile)), policy_(policy) {}

    // Installs the callbacks on `loader`; this object must outlive the load.
    void install(tinygltf::TinyGLTF& loader);

    // Throws the first refusal of a load, if there was one.
    void rethrowRefusal() const;

private:
    static bool fileExists(const std::string& path, void* self);
    static std::string expandFilePath(const std::string& path, void* self);
    static bool readWholeFile(std::vector<unsigned char>* out, std::string* error, const std::string& path, void* self);
    static bool writeWholeFile(std::string* error, const std::string& path, const std::vector<unsigned char>& contents, void* self);
    // The file `path` (a URI tinygltf has percent-decoded) names, or empty after a refusal.
    std::filesystem::path resolve(const std::string& path);

    std::filesystem::path gltfFile_;
    const InputPolicy& policy_;
    std::exception_ptr refusal_;
};

}  // namespace rasterpipe::gltf
