#include "gltf_source.hpp"

#include <cctype>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

namespace rasterpipe::gltf {

namespace {

// glTF 2.0 §4.4.2 "Header", §4.4.3 "Chunks".
constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kChunkTypeJson = 0x4E4F534A;  // "JSON"
constexpr std::size_t kGlbHeaderBytes = 12, kChunkHeaderBytes = 8;

std::uint32_t littleEndian32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16 |
           static_cast<std::uint32_t>(p[3]) << 24;
}

// Reads a whole file after checking that its size fits the budget.
std::vector<unsigned char> readCheckedFile(const std::filesystem::path& path, const InputPolicy& policy,
                                           const std::string& namingFile, const std::string& place) {
    const std::string file = path.string();
    std::error_code error;
    if (!std::filesystem::exists(path, error)) throw InputError(file, "", "no such file");
    if (std::filesystem::is_directory(path, error)) throw InputError(file, "", "is a directory, not a file");
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (error) throw InputError(file, "", "cannot read the file: " + error.message());
    policy.requireMemory(size, "reading " + file, namingFile, place);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(file, "", "cannot open the file for reading");
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(file, "", "cannot read the file (it changed while being read)");
    return bytes;
}

}  // namespace

GltfSource readGltfSource(const std::filesystem::path& path, const InputPolicy& policy, std::vector<std::string>& warnings) {
    const std::string file = path.string();
    GltfSource source;
    source.bytes = readCheckedFile(path, policy, file, "");
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    source.binary = extension == ".glb";
    if (!source.binary) {
        source.json = std::string_view(reinterpret_cast<const char*>(source.bytes.data()), source.bytes.size());
        return source;
    }
    const std::vector<unsigned char>& b = source.bytes;
    if (b.size() < kGlbHeaderBytes + kChunkHeaderBytes) {
        throw InputError(file, "", "a .glb file has at least 20 bytes (header and JSON chunk header, glTF 2.0 §4.4), this one " +
                                       std::to_string(b.size()));
    }
    if (littleEndian32(&b[0]) != kGlbMagic) throw InputError(file, "header.magic", "is not \"glTF\": not a binary glTF file (glTF 2.0 §4.4.2)");
    const std::uint32_t version = littleEndian32(&b[4]);
    if (version != kGlbVersion) {
        throw InputError(file, "header.version", "the .glb container is version " + std::to_string(version) +
                                                     "; rasterpipe reads version 2 (glTF 2.0 §4.4.2)");
    }
    const std::uint32_t length = littleEndian32(&b[8]);
    if (length > b.size()) {
        throw InputError(file, "header.length", "says " + std::to_string(length) + " bytes, but the file has " +
                                                    std::to_string(b.size()) + ": it is truncated");
    }
    if (length < b.size()) {
        warnings.push_back(file + ": header.length: says " + std::to_string(length) + " bytes, the file has " +
                           std::to_string(b.size()) + "; the bytes after " + std::to_string(length) + " are ignored");
    }
    const std::uint32_t jsonLength = littleEndian32(&b[12]);
    if (littleEndian32(&b[16]) != kChunkTypeJson) throw InputError(file, "chunks[0]", "the first chunk must be the JSON chunk (glTF 2.0 §4.4.3)");
    if (jsonLength > length - kGlbHeaderBytes - kChunkHeaderBytes) {
        throw InputError(file, "chunks[0].chunkLength", std::to_string(jsonLength) + " bytes do not fit in the file's " +
                                                            std::to_string(length) + " bytes");
    }
    source.json = std::string_view(reinterpret_cast<const char*>(b.data()) + kGlbHeaderBytes + kChunkHeaderBytes, jsonLength);
    return source;
}

void GltfFileAccess::install(tinygltf::TinyGLTF& loader) {
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &GltfFileAccess::fileExists;
    callbacks.ExpandFilePath = &GltfFileAccess::expandFilePath;
    callbacks.ReadWholeFile = &GltfFileAccess::readWholeFile;
    callbacks.WriteWholeFile = &GltfFileAccess::writeWholeFile;
    callbacks.user_data = this;
    loader.SetFsCallbacks(callbacks);
}

void GltfFileAccess::rethrowRefusal() const {
    if (refusal_) std::rethrow_exception(refusal_);
}

std::filesystem::path GltfFileAccess::resolve(const std::string& path) {
    if (refusal_) return {};
    try {
        // tinygltf asks for "URI" and "./URI" (it joins the URI to the base folder, which is
        // empty here, and to "."): both are relative to the glTF file.
        return resolveConfinedReference(path, ReferenceSyntax::Path, gltfFile_, policy_.confinement, "uri");
    } catch (const InputError&) {
        refusal_ = std::current_exception();
        return {};
    }
}

bool GltfFileAccess::fileExists(const std::string& path, void* self) {
    std::filesystem::path target = static_cast<GltfFileAccess*>(self)->resolve(path);
    std::error_code error;
    return !target.empty() && std::filesystem::is_regular_file(target, error);
}

std::string GltfFileAccess::expandFilePath(const std::string& path, void*) { return path; }

bool GltfFileAccess::readWholeFile(std::vector<unsigned char>* out, std::string* error, const std::string& path, void* self) {
    auto* access = static_cast<GltfFileAccess*>(self);
    std::filesystem::path target = access->resolve(path);
    if (target.empty()) {
        if (error) *error = "refused by the confinement rule";
        return false;
    }
    const std::string file = access->gltfFile_.string();
    std::error_code sizeError;
    const std::uintmax_t size = std::filesystem::file_size(target, sizeError);
    try {
        // Over the memory limit is a refusal of the whole glTF file, as a confinement breach is.
        if (!sizeError) access->policy_.requireMemory(size, "reading " + target.string(), file, "uri '" + path + "'");
    } catch (const InputError&) {
        access->refusal_ = std::current_exception();
        if (error) *error = "over the memory limit";
        return false;
    }
    try {
        *out = readCheckedFile(target, access->policy_, file, "uri '" + path + "'");
        return true;
    } catch (const InputError& failure) {
        // A file that cannot be read is tinygltf's to report (an image: a warning).
        if (error) *error = failure.what();
        return false;
    }
}

bool GltfFileAccess::writeWholeFile(std::string* error, const std::string&, const std::vector<unsigned char>&, void*) {
    if (error) *error = "rasterpipe does not write glTF files";
    return false;
}

}  // namespace rasterpipe::gltf
