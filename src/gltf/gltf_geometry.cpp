#include "gltf_geometry.hpp"

#include <utility>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

#include "gltf_accessor.hpp"

namespace rasterpipe::gltf {

namespace {

AccessorValues readAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const char* name,
                             std::initializer_list<int> componentCounts, std::size_t vertexCount,
                             const std::string& file, const std::string& place) {
    const std::string attributePlace = place + ".attributes." + name;
    AccessorValues values = readAccessor(model, primitive.attributes.at(name), file, attributePlace);
    bool typeOk = false;
    for (int c : componentCounts) typeOk = typeOk || values.components == c;
    if (!typeOk) {
        std::string expected;
        for (int c : componentCounts) expected += (expected.empty() ? "" : " or ") + std::string(c == 1 ? "SCALAR" : "VEC") + (c == 1 ? "" : std::to_string(c));
        throw InputError(file, attributePlace, "expected an accessor of type " + expected);
    }
    if (vertexCount != 0 && values.count != vertexCount) {
        throw InputError(file, attributePlace, "has " + std::to_string(values.count) + " elements but POSITION has " +
                                                   std::to_string(vertexCount) + " (§3.7.2.1: all attributes have the same count)");
    }
    return values;
}

}  // namespace

std::shared_ptr<ObjectSpaceMesh> readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                               const std::string& file, const std::string& place, std::string& warning) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN) throw InputError(file, place + ".mode", "unknown mode " + std::to_string(mode));
    if (!primitive.attributes.count("POSITION")) {
        warning = file + ": " + place + ": no POSITION attribute; the primitive is not rendered (§3.7.2.1)";
        return nullptr;
    }
    auto mesh = std::make_shared<ObjectSpaceMesh>();
    AccessorValues positions = readAttribute(model, primitive, "POSITION", {3}, 0, file, place);
    const std::size_t n = positions.count;
    mesh->vertices.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh->vertices[i].position = {positions.at(i, 0), positions.at(i, 1), positions.at(i, 2)};
    if (primitive.attributes.count("NORMAL")) {
        AccessorValues normals = readAttribute(model, primitive, "NORMAL", {3}, n, file, place);
        for (std::size_t i = 0; i < n; ++i) mesh->vertices[i].normal = {normals.at(i, 0), normals.at(i, 1), normals.at(i, 2)};
    }
    if (primitive.attributes.count("TANGENT")) {
        // §3.7.2.1: XYZW, xyz normalised, w = ±1 the bitangent's handedness. A w that is not ±1
        // is taken by its sign (exporters write ±1; 0 would mean "no tangent" downstream).
        AccessorValues tangents = readAttribute(model, primitive, "TANGENT", {4}, n, file, place);
        for (std::size_t i = 0; i < n; ++i) {
            mesh->vertices[i].tangent = {static_cast<float>(tangents.at(i, 0)), static_cast<float>(tangents.at(i, 1)),
                                         static_cast<float>(tangents.at(i, 2)), tangents.at(i, 3) < 0 ? -1.0f : 1.0f};
        }
    }
    if (primitive.attributes.count("COLOR_0")) {
        AccessorValues colors = readAttribute(model, primitive, "COLOR_0", {3, 4}, n, file, place);
        for (std::size_t i = 0; i < n; ++i) {
            mesh->vertices[i].color = {static_cast<float>(colors.at(i, 0)), static_cast<float>(colors.at(i, 1)),
                                       static_cast<float>(colors.at(i, 2)),
                                       colors.components == 4 ? static_cast<float>(colors.at(i, 3)) : 1.0f};
        }
    }
    for (int set = 0; set < 2; ++set) {
        const char* name = set == 0 ? "TEXCOORD_0" : "TEXCOORD_1";
        if (!primitive.attributes.count(name)) continue;
        AccessorValues uv = readAttribute(model, primitive, name, {2}, n, file, place);
        for (std::size_t i = 0; i < n; ++i) {
            Vec2f t{static_cast<float>(uv.at(i, 0)), static_cast<float>(uv.at(i, 1))};
            (set == 0 ? mesh->vertices[i].texcoord : mesh->vertices[i].texcoord1) = t;
        }
    }

    // The vertex sequence the mode walks: the index accessor, or 0 … n−1.
    std::vector<std::uint32_t> sequence;
    if (primitive.indices >= 0) {
        const std::string indexPlace = place + ".indices";
        IndexAccessorValues indices = readIndexAccessor(model, primitive.indices, file, indexPlace);
        for (std::size_t i = 0; i < indices.count; ++i) {
            std::uint32_t v = indices.values[i];
            if (v >= n) {
                throw InputError(file, indexPlace, "index " + std::to_string(v) + " (element " + std::to_string(i) +
                                                       ") is beyond the vertex count " + std::to_string(n));
            }
        }
        sequence = std::move(indices.values);
    } else {
        sequence.resize(n);
        for (std::size_t i = 0; i < n; ++i) sequence[i] = static_cast<std::uint32_t>(i);
    }
    const std::size_t count = sequence.size();
    auto& out = mesh->indices;
    auto requireMultiple = [&](std::size_t k, const char* modeName) {
        if (count % k != 0) {
            throw InputError(file, place, std::string(modeName) + " needs a multiple of " + std::to_string(k) +
                                              " vertices, got " + std::to_string(count));
        }
    };
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            mesh->topology = Topology::Points;
            out = std::move(sequence);
            break;
        case TINYGLTF_MODE_LINE:
            mesh->topology = Topology::Lines;
            requireMultiple(2, "LINES");
            out = std::move(sequence);
            break;
        case TINYGLTF_MODE_LINE_STRIP:
        case TINYGLTF_MODE_LINE_LOOP:
            mesh->topology = Topology::Lines;
            for (std::size_t i = 0; i + 1 < count; ++i) {
                out.push_back(sequence[i]);
                out.push_back(sequence[i + 1]);
            }
            if (mode == TINYGLTF_MODE_LINE_LOOP && count >= 2) {
                out.push_back(sequence[count - 1]);
                out.push_back(sequence[0]);
            }
            break;
        case TINYGLTF_MODE_TRIANGLES:
            requireMultiple(3, "TRIANGLES");
            out = std::move(sequence);
            break;
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            // §3.7.2.1: p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2−i%2)}}, which keeps every
            // triangle's winding the same as the first one's.
            for (std::size_t i = 0; i + 2 < count; ++i) {
                out.push_back(sequence[i]);
                out.push_back(sequence[i + 1 + i % 2]);
                out.push_back(sequence[i + 2 - i % 2]);
            }
            break;
        case TINYGLTF_MODE_TRIANGLE_FAN:
            // §3.7.2.1: p_i = {v_{i+1}, v_{i+2}, v_0}.
            for (std::size_t i = 0; i + 2 < count; ++i) {
                out.push_back(sequence[i + 1]);
                out.push_back(sequence[i + 2]);
                out.push_back(sequence[0]);
            }
            break;
        default: break;
    }
    return mesh;
}

}  // namespace rasterpipe::gltf
