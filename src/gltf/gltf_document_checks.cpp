#include "gltf_document_checks.hpp"

#include <algorithm>
#include <cstring>
#include <regex>

#include <nlohmann/json.hpp>

#include <rasterpipe/io/data_uri.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/json_nesting.hpp>

namespace rasterpipe::gltf {

namespace {

// The glTF version rasterpipe implements.
constexpr int kMajorVersion = 2, kMinorVersion = 0;

struct Version {
    int major = 0, minor = 0;
};

// glTF 2.0 §5.2 "Asset": "<major>.<minor>", digits only.
Version parseVersion(const nlohmann::json& value, const std::string& file, const std::string& place) {
    static const std::regex pattern("^([0-9]{1,9})\\.([0-9]{1,9})$");
    std::smatch match;
    std::string text = value.is_string() ? value.get<std::string>() : value.dump();
    if (!value.is_string() || !std::regex_match(text, match, pattern)) {
        throw InputError(file, place, "expected a version \"MAJOR.MINOR\" such as \"2.0\", got " + value.dump());
    }
    return {std::stoi(match[1].str()), std::stoi(match[2].str())};
}

bool newerThanImplemented(Version v) { return v.major > kMajorVersion || (v.major == kMajorVersion && v.minor > kMinorVersion); }

void checkAsset(const nlohmann::json& root, const std::string& file) {
    auto asset = root.find("asset");
    if (asset == root.end() || !asset->is_object() || !asset->contains("version")) {
        throw InputError(file, "asset.version", "is required (glTF 2.0 §5.2): the file does not say which glTF version it is");
    }
    Version version = parseVersion(asset->at("version"), file, "asset.version");
    if (version.major != kMajorVersion) {
        throw InputError(file, "asset.version", "the file is glTF " + asset->at("version").get<std::string>() +
                                                    "; rasterpipe reads glTF 2.x (glTF 2.0 §3.3: a different major version is "
                                                    "not compatible)");
    }
    auto minVersion = asset->find("minVersion");
    if (minVersion != asset->end()) {
        Version minimum = parseVersion(*minVersion, file, "asset.minVersion");
        if (minimum.major > version.major || (minimum.major == version.major && minimum.minor > version.minor)) {
            throw InputError(file, "asset.minVersion", "is greater than asset.version, which glTF 2.0 §5.2 forbids");
        }
        if (newerThanImplemented(minimum)) {
            throw InputError(file, "asset.minVersion", "the file needs at least glTF " + minVersion->get<std::string>() +
                                                           "; rasterpipe implements glTF 2.0");
        }
    }
}

bool startsWith(const std::vector<unsigned char>& bytes, std::initializer_list<unsigned char> prefix) {
    return bytes.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), bytes.begin());
}

// A data: URI that tinygltf will decode: validated, of an allowed media type, written in the
// one form tinygltf recognises ("data:TYPE;base64,").
DataUri checkedDataUri(const std::string& uri, std::initializer_list<const char*> mediaTypes, const std::string& file,
                       const std::string& place) {
    DataUri data = parseDataUri(uri, file, place);
    std::string allowed;
    bool ok = false;
    for (const char* type : mediaTypes) {
        ok = ok || data.mediaType == type;
        allowed += (allowed.empty() ? "" : " or ") + std::string(type);
    }
    if (!ok) {
        throw InputError(file, place, "the data: URI's media type is '" + data.mediaType + "'; here it must be " + allowed +
                                          " (glTF 2.0 §3.2, §3.6.1, §3.8.3)");
    }
    const std::string canonical = "data:" + data.mediaType + ";base64,";
    if (uri.compare(0, canonical.size(), canonical) != 0) {
        throw InputError(file, place, "write the data: URI's header as '" + canonical + "' (lower case, no parameters)");
    }
    return data;
}

void checkBuffers(const nlohmann::json& root, const std::filesystem::path& path, const InputPolicy& policy) {
    const std::string file = path.string();
    auto buffers = root.find("buffers");
    if (buffers == root.end() || !buffers->is_array()) return;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        const nlohmann::json& buffer = (*buffers)[i];
        const std::string place = "buffers[" + std::to_string(i) + "]";
        if (!buffer.is_object()) continue;  // tinygltf reports it
        auto byteLength = buffer.find("byteLength");
        if (byteLength == buffer.end() || !byteLength->is_number_unsigned() || byteLength->get<std::uint64_t>() == 0) {
            throw InputError(file, place + ".byteLength", "must be an integer ≥ 1 (glTF 2.0 §5.10)");
        }
        const std::uint64_t bytes = byteLength->get<std::uint64_t>();
        policy.chargeMemory(bytes, "the buffer", file, place + ".byteLength");
        auto uri = buffer.find("uri");
        if (uri == buffer.end()) continue;  // the .glb's BIN chunk (tinygltf checks its length)
        if (!uri->is_string()) throw InputError(file, place + ".uri", "expected a string");
        const std::string text = uri->get<std::string>();
        if (isDataUri(text)) {
            DataUri data = checkedDataUri(text, {"application/octet-stream", "application/gltf-buffer"}, file, place + ".uri");
            if (data.decodedSize != bytes) {
                throw InputError(file, place + ".uri", "the data: URI holds " + std::to_string(data.decodedSize) +
                                                           " bytes, but byteLength says " + std::to_string(bytes));
            }
        } else {
            resolveConfinedReference(text, ReferenceSyntax::Uri, path, policy.confinement, place + ".uri");
        }
    }
}

void checkImages(const nlohmann::json& root, const std::filesystem::path& path, const InputPolicy& policy) {
    const std::string file = path.string();
    auto images = root.find("images");
    if (images == root.end() || !images->is_array()) return;
    for (std::size_t i = 0; i < images->size(); ++i) {
        const nlohmann::json& image = (*images)[i];
        const std::string place = "images[" + std::to_string(i) + "].uri";
        if (!image.is_object() || !image.contains("uri")) continue;
        if (!image["uri"].is_string()) throw InputError(file, place, "expected a string");
        const std::string text = image["uri"].get<std::string>();
        if (!isDataUri(text)) {
            resolveConfinedReference(text, ReferenceSyntax::Uri, path, policy.confinement, place);
            continue;
        }
        DataUri data = checkedDataUri(text, {"image/png", "image/jpeg"}, file, place);
        policy.requireMemory(data.decodedSize, "the embedded image", file, place);
        // The media type must match the content (glTF 2.0 §3.2): the first bytes say which it is.
        std::vector<unsigned char> head = decodeBase64(data.payload.substr(0, std::min<std::size_t>(data.payload.size(), 12)));
        bool png = startsWith(head, {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'});
        bool jpeg = startsWith(head, {0xFF, 0xD8, 0xFF});
        if ((data.mediaType == "image/png" && !png) || (data.mediaType == "image/jpeg" && !jpeg)) {
            throw InputError(file, place, "the data: URI says " + data.mediaType + ", but its bytes are " +
                                              (png ? "a PNG image" : jpeg ? "a JPEG image" : "neither a PNG nor a JPEG image"));
        }
    }
}

}  // namespace

void checkGltfDocument(std::string_view json, const std::filesystem::path& path, const InputPolicy& policy) {
    const std::string file = path.string();
    checkJsonNesting(json, file);
    // The text is about to be parsed by tinygltf as well: it costs about as much again as the
    // parse tree (an estimate: a few times the text for numbers, once for strings).
    policy.requireMemory(json.size() * 4, "parsing the JSON", file, "");
    nlohmann::json root = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (root.is_discarded() || !root.is_object()) return;  // tinygltf says where the syntax breaks
    checkAsset(root, file);
    checkBuffers(root, path, policy);
    checkImages(root, path, policy);
}

}  // namespace rasterpipe::gltf
