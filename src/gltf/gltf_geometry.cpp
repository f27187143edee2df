#include "gltf_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

#include "gltf_accessor.hpp"

namespace rasterpipe::gltf {

namespace {

// The attributes rasterpipe reads; every other one gets a warning saying why it is ignored.
const char* const kReadAttributes[] = {"POSITION", "NORMAL", "TANGENT", "COLOR_0", "TEXCOORD_0", "TEXCOORD_1"};

std::string whyIgnored(const std::string& name) {
    if (name.rfind("TEXCOORD_", 0) == 0) return "only TEXCOORD_0 and TEXCOORD_1 are read";
    if (name.rfind("COLOR_", 0) == 0) return "only COLOR_0 is read";
    if (!name.empty() && name[0] == '_') return "an application-specific attribute (glTF 2.0 §3.7.2.1)";
    return "not a glTF 2.0 attribute rasterpipe knows";
}

AccessorValues readAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const char* name,
                             std::initializer_list<int> componentCounts, std::size_t vertexCount,
                             const std::string& file, const std::string& place, const InputPolicy& input) {
    const std::string attributePlace = place + ".attributes." + name;
    AccessorValues values = readAccessor(model, primitive.attributes.at(name), file, attributePlace, input);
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

// Marks the vertices whose values in `values` are not finite (only FLOAT components can be:
// integers, normalized or not, always are).
void markNonFinite(const AccessorValues& values, const std::string& attributePlace, std::vector<bool>& bad,
                   std::string& first) {
    if (values.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return;
    for (std::size_t i = 0; i < values.count; ++i) {
        for (int c = 0; c < values.components; ++c) {
            if (std::isfinite(values.at(i, c))) continue;
            if (bad.empty()) bad.assign(values.count, false);
            bad[i] = true;
            if (first.empty()) first = attributePlace + "[" + std::to_string(i) + "]";
            break;
        }
    }
}

// Drops the primitives (groups of `perPrimitive` indices) that use a bad vertex, then the bad
// vertices themselves, renumbering the indices. Returns the primitives dropped.
std::size_t dropNonFinite(ObjectSpaceMesh& mesh, const std::vector<bool>& bad, std::size_t perPrimitive) {
    std::vector<std::uint32_t>& indices = mesh.indices;
    std::size_t kept = 0, dropped = 0;
    for (std::size_t i = 0; i + perPrimitive <= indices.size(); i += perPrimitive) {
        bool usesBad = false;
        for (std::size_t k = 0; k < perPrimitive; ++k) usesBad = usesBad || bad[indices[i + k]];
        if (usesBad) {
            ++dropped;
            continue;
        }
        for (std::size_t k = 0; k < perPrimitive; ++k) indices[kept++] = indices[i + k];
    }
    indices.resize(kept);
    std::vector<std::uint32_t> renumbered(mesh.vertices.size());
    std::size_t next = 0;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        if (bad[v]) continue;
        renumbered[v] = static_cast<std::uint32_t>(next);
        mesh.vertices[next++] = mesh.vertices[v];
    }
    mesh.vertices.resize(next);
    for (std::uint32_t& index : indices) index = renumbered[index];
    return dropped;
}

}  // namespace

std::string NonFiniteTally::warning(const std::string& file) const {
    return file + ": " + std::to_string(vertices) + (vertices == 1 ? " vertex" : " vertices") +
           " with non-finite values (NaN or infinity; the first at " + first + ") dropped, and with them " +
           std::to_string(primitives) + (primitives == 1 ? " triangle, line or point" : " triangles, lines or points") +
           " (docs/reliability.md, \"Non-finite numbers\")";
}

std::shared_ptr<ObjectSpaceMesh> readPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                               const std::string& file, const std::string& place, const InputPolicy& input,
                                               std::vector<std::string>& warnings, NonFiniteTally& nonFinite) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN) throw InputError(file, place + ".mode", "unknown mode " + std::to_string(mode));
    if (!primitive.attributes.count("POSITION")) {
        warnings.push_back(file + ": " + place + ": no POSITION attribute; the primitive is not rendered (§3.7.2.1)");
        return nullptr;
    }
    for (const auto& attribute : primitive.attributes) {
        if (std::find(std::begin(kReadAttributes), std::end(kReadAttributes), attribute.first) != std::end(kReadAttributes)) continue;
        // Read by gltf_deformation.hpp when a skin uses the primitive.
        if (attribute.first.rfind("JOINTS_", 0) == 0 || attribute.first.rfind("WEIGHTS_", 0) == 0) continue;
        warnings.push_back(file + ": " + place + ".attributes." + attribute.first + ": ignored (" + whyIgnored(attribute.first) + ")");
    }
    auto mesh = std::make_shared<ObjectSpaceMesh>();
    std::vector<bool> bad;  // vertices with a non-finite value; empty while there are none
    std::string firstBad;
    AccessorValues positions = readAttribute(model, primitive, "POSITION", {3}, 0, file, place, input);
    markNonFinite(positions, place + ".attributes.POSITION", bad, firstBad);
    const std::size_t n = positions.count;
    input.chargeMemory(multiplyBytes(n, sizeof(ObjectSpaceVertex)), std::to_string(n) + " vertices", file, place);
    mesh->vertices.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh->vertices[i].position = {positions.at(i, 0), positions.at(i, 1), positions.at(i, 2)};
    positions = {};
    if (primitive.attributes.count("NORMAL")) {
        AccessorValues normals = readAttribute(model, primitive, "NORMAL", {3}, n, file, place, input);
        markNonFinite(normals, place + ".attributes.NORMAL", bad, firstBad);
        for (std::size_t i = 0; i < n; ++i) mesh->vertices[i].normal = {normals.at(i, 0), normals.at(i, 1), normals.at(i, 2)};
    }
    if (primitive.attributes.count("TANGENT")) {
        // §3.7.2.1: XYZW, xyz normalised, w = ±1 the bitangent's handedness. A w that is not ±1
        // is taken by its sign (exporters write ±1; 0 would mean "no tangent" downstream).
        AccessorValues tangents = readAttribute(model, primitive, "TANGENT", {4}, n, file, place, input);
        markNonFinite(tangents, place + ".attributes.TANGENT", bad, firstBad);
        for (std::size_t i = 0; i < n; ++i) {
            mesh->vertices[i].tangent = {static_cast<float>(tangents.at(i, 0)), static_cast<float>(tangents.at(i, 1)),
                                         static_cast<float>(tangents.at(i, 2)), tangents.at(i, 3) < 0 ? -1.0f : 1.0f};
        }
    }
    if (primitive.attributes.count("COLOR_0")) {
        AccessorValues colors = readAttribute(model, primitive, "COLOR_0", {3, 4}, n, file, place, input);
        markNonFinite(colors, place + ".attributes.COLOR_0", bad, firstBad);
        for (std::size_t i = 0; i < n; ++i) {
            mesh->vertices[i].color = {static_cast<float>(colors.at(i, 0)), static_cast<float>(colors.at(i, 1)),
                                       static_cast<float>(colors.at(i, 2)),
                                       colors.components == 4 ? static_cast<float>(colors.at(i, 3)) : 1.0f};
        }
    }
    for (int set = 0; set < 2; ++set) {
        const char* name = set == 0 ? "TEXCOORD_0" : "TEXCOORD_1";
        if (!primitive.attributes.count(name)) continue;
        AccessorValues uv = readAttribute(model, primitive, name, {2}, n, file, place, input);
        markNonFinite(uv, place + ".attributes." + name, bad, firstBad);
        for (std::size_t i = 0; i < n; ++i) {
            Vec2f t{static_cast<float>(uv.at(i, 0)), static_cast<float>(uv.at(i, 1))};
            (set == 0 ? mesh->vertices[i].texcoord : mesh->vertices[i].texcoord1) = t;
        }
    }

    // The vertex sequence the mode walks: the index accessor, or 0 … n−1.
    std::vector<std::uint32_t> sequence;
    if (primitive.indices >= 0) {
        const std::string indexPlace = place + ".indices";
        IndexAccessorValues indices = readIndexAccessor(model, primitive.indices, file, indexPlace, input);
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
    // Strips, fans and loops expand to at most three indices per vertex walked.
    input.chargeMemory(multiplyBytes(count, 3 * sizeof(std::uint32_t)), std::to_string(count) + " indices", file, place);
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
    if (!bad.empty()) {
        const std::size_t perPrimitive = mesh->topology == Topology::Triangles ? 3 : mesh->topology == Topology::Lines ? 2 : 1;
        if (nonFinite.first.empty()) nonFinite.first = firstBad;
        nonFinite.primitives += dropNonFinite(*mesh, bad, perPrimitive);
        nonFinite.vertices += n - mesh->vertices.size();
    }
    return mesh;
}

}  // namespace rasterpipe::gltf
