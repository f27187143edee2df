#include "gltf_deformation.hpp"

#include <cmath>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

#include "gltf_accessor.hpp"

namespace rasterpipe::gltf {

namespace {

// The accessor reader hands non-finite floats on (the mesh reader drops such vertices); a
// deformation cannot drop anything, so it refuses them.
void requireFinite(const AccessorValues& values, const std::string& file, const std::string& place) {
    for (std::size_t i = 0; i < values.values.size(); ++i) {
        if (!std::isfinite(values.values[i])) {
            throw InputError(file, place, "element " + std::to_string(i / static_cast<std::size_t>(values.components)) +
                                              " holds a non-finite value (NaN or infinity)");
        }
    }
}

std::vector<Vec3d> readDeltas(const tinygltf::Model& model, int accessor, std::size_t vertexCount, const std::string& file,
                              const std::string& place) {
    AccessorValues values = readAccessor(model, accessor, file, place);
    requireFinite(values, file, place);
    if (values.components != 3) throw InputError(file, place, "expected a VEC3 accessor (§3.7.2.2)");
    if (values.count != vertexCount) {
        throw InputError(file, place, "has " + std::to_string(values.count) + " elements but POSITION has " + std::to_string(vertexCount));
    }
    std::vector<Vec3d> deltas(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) deltas[i] = {values.at(i, 0), values.at(i, 1), values.at(i, 2)};
    return deltas;
}

}  // namespace

Skin readSkin(const tinygltf::Model& model, int skinIndex, const std::string& file) {
    const std::string place = "skins[" + std::to_string(skinIndex) + "]";
    if (skinIndex < 0 || static_cast<std::size_t>(skinIndex) >= model.skins.size()) {
        throw InputError(file, place, "skin " + std::to_string(skinIndex) + " does not exist");
    }
    const tinygltf::Skin& s = model.skins[static_cast<std::size_t>(skinIndex)];
    if (s.joints.empty()) throw InputError(file, place + ".joints", "a skin needs at least one joint");
    Skin skin;
    for (std::size_t j = 0; j < s.joints.size(); ++j) {
        if (s.joints[j] < 0 || static_cast<std::size_t>(s.joints[j]) >= model.nodes.size()) {
            throw InputError(file, place + ".joints[" + std::to_string(j) + "]", "node " + std::to_string(s.joints[j]) + " does not exist");
        }
        skin.joints.push_back(s.joints[j]);
    }
    skin.inverseBind.assign(s.joints.size(), Mat4d::identity());
    if (s.inverseBindMatrices >= 0) {
        const std::string ibmPlace = place + ".inverseBindMatrices";
        AccessorValues m = readAccessor(model, s.inverseBindMatrices, file, ibmPlace);
        requireFinite(m, file, ibmPlace);
        if (m.components != 16 || m.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
            throw InputError(file, ibmPlace, "expected a MAT4 FLOAT accessor (§3.7.3.1)");
        }
        if (m.count < s.joints.size()) {
            throw InputError(file, ibmPlace, "has " + std::to_string(m.count) + " matrices for " + std::to_string(s.joints.size()) + " joints");
        }
        for (std::size_t j = 0; j < s.joints.size(); ++j) {
            skin.inverseBind[j] = Mat4d::fromColumnMajor(&m.values[j * 16]);
            if (!skin.inverseBind[j].isAffine()) {
                throw InputError(file, ibmPlace, "matrix " + std::to_string(j) + ": the last row must be 0, 0, 0, 1");
            }
        }
    }
    return skin;
}

PrimitiveDeformation readPrimitiveDeformation(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                                              std::size_t vertexCount, std::size_t jointCount, const std::string& file,
                                              const std::string& place) {
    PrimitiveDeformation d;
    d.vertexCount = vertexCount;
    for (std::size_t t = 0; t < primitive.targets.size(); ++t) {
        const std::string targetPlace = place + ".targets[" + std::to_string(t) + "]";
        const auto& target = primitive.targets[t];
        auto read = [&](const char* name) {
            auto it = target.find(name);
            return it == target.end() ? std::vector<Vec3d>{} : readDeltas(model, it->second, vertexCount, file, targetPlace + "." + name);
        };
        d.positionDeltas.push_back(read("POSITION"));
        d.normalDeltas.push_back(read("NORMAL"));
        d.tangentDeltas.push_back(read("TANGENT"));
    }
    if (jointCount == 0) return d;
    // Every JOINTS_n / WEIGHTS_n pair, n = 0, 1, … until one is missing (§3.7.3.3).
    std::vector<std::pair<AccessorValues, AccessorValues>> sets;
    for (int n = 0;; ++n) {
        const std::string jointsName = "JOINTS_" + std::to_string(n), weightsName = "WEIGHTS_" + std::to_string(n);
        bool hasJoints = primitive.attributes.count(jointsName) != 0, hasWeights = primitive.attributes.count(weightsName) != 0;
        if (!hasJoints && !hasWeights) break;
        if (hasJoints != hasWeights) {
            throw InputError(file, place + ".attributes", jointsName + " and " + weightsName + " must come together (§3.7.3.3)");
        }
        const std::string jp = place + ".attributes." + jointsName, wp = place + ".attributes." + weightsName;
        AccessorValues joints = readAccessor(model, primitive.attributes.at(jointsName), file, jp);
        AccessorValues weights = readAccessor(model, primitive.attributes.at(weightsName), file, wp);
        requireFinite(weights, file, wp);
        if (joints.components != 4 || (joints.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                       joints.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)) {
            throw InputError(file, jp, "expected a VEC4 accessor of UNSIGNED_BYTE or UNSIGNED_SHORT (§3.7.3.3)");
        }
        if (weights.components != 4) throw InputError(file, wp, "expected a VEC4 accessor (§3.7.3.3)");
        for (const auto* values : {&joints, &weights}) {
            if (values->count != vertexCount) {
                throw InputError(file, values == &joints ? jp : wp,
                                 "has " + std::to_string(values->count) + " elements but POSITION has " + std::to_string(vertexCount));
            }
        }
        for (std::size_t i = 0; i < joints.values.size(); ++i) {
            if (joints.values[i] >= static_cast<double>(jointCount) && weights.values[i] != 0) {
                throw InputError(file, jp, "vertex " + std::to_string(i / 4) + " names joint " +
                                               std::to_string(static_cast<long long>(joints.values[i])) + " of a skin with " +
                                               std::to_string(jointCount) + " joints");
            }
            if (weights.values[i] < 0) throw InputError(file, wp, "vertex " + std::to_string(i / 4) + " has a negative weight (§3.7.3.3)");
        }
        sets.emplace_back(std::move(joints), std::move(weights));
    }
    if (sets.empty()) return d;
    d.influencesPerVertex = 4 * sets.size();
    d.joints.resize(vertexCount * d.influencesPerVertex);
    d.weights.resize(vertexCount * d.influencesPerVertex);
    for (std::size_t i = 0; i < vertexCount; ++i) {
        for (std::size_t s = 0; s < sets.size(); ++s) {
            for (int c = 0; c < 4; ++c) {
                std::size_t slot = i * d.influencesPerVertex + 4 * s + static_cast<std::size_t>(c);
                double weight = sets[s].second.at(i, c);
                // A zero weight may name any joint (exporters pad with 0): point it at joint 0.
                d.joints[slot] = weight != 0 ? static_cast<std::uint32_t>(sets[s].first.at(i, c)) : 0;
                d.weights[slot] = weight;
            }
        }
    }
    return d;
}

std::shared_ptr<const ObjectSpaceMesh> deformPrimitive(const ObjectSpaceMesh& rest, const PrimitiveDeformation& d,
                                                       const std::vector<double>& morphWeights,
                                                       const std::vector<Mat4d>& jointMatrices) {
    auto mesh = std::make_shared<ObjectSpaceMesh>(rest);
    for (std::size_t k = 0; k < d.targetCount(); ++k) {
        const double w = k < morphWeights.size() ? morphWeights[k] : 0.0;
        if (w == 0) continue;
        if (!d.positionDeltas[k].empty())
            for (std::size_t i = 0; i < d.vertexCount; ++i) mesh->vertices[i].position += d.positionDeltas[k][i] * w;
        if (!d.normalDeltas[k].empty())
            for (std::size_t i = 0; i < d.vertexCount; ++i) mesh->vertices[i].normal += d.normalDeltas[k][i] * w;
        // §3.7.2.2: TANGENT displacements move xyz; w (the handedness) stays.
        if (!d.tangentDeltas[k].empty()) {
            for (std::size_t i = 0; i < d.vertexCount; ++i) {
                Vec4f& t = mesh->vertices[i].tangent;
                Vec3d moved = Vec3d{t.x, t.y, t.z} + d.tangentDeltas[k][i] * w;
                t = {static_cast<float>(moved.x), static_cast<float>(moved.y), static_cast<float>(moved.z), t.w};
            }
        }
    }
    if (!d.isSkinned() || jointMatrices.empty()) return mesh;
    for (std::size_t i = 0; i < d.vertexCount; ++i) {
        Mat4d blend;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) blend.m[r][c] = 0;
        for (std::size_t s = 0; s < d.influencesPerVertex; ++s) {
            const double w = d.weights[i * d.influencesPerVertex + s];
            if (w == 0) continue;
            const Mat4d& joint = jointMatrices[d.joints[i * d.influencesPerVertex + s]];
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c) blend.m[r][c] += w * joint.m[r][c];
        }
        blend.m[3][3] = 1;
        ObjectSpaceVertex& v = mesh->vertices[i];
        v.position = transformPoint(blend, v.position);
        Mat3d linear = blend.upperLeft3x3();
        if (linear.determinant() != 0 && (v.normal.x != 0 || v.normal.y != 0 || v.normal.z != 0)) {
            Vec3d n = normalMatrix(blend) * v.normal;
            double len = length(n);
            v.normal = len > 0 ? n / len : Vec3d{0, 0, 0};
        }
        // A tangent lies in the surface: it moves with the surface (M, not M⁻ᵀ).
        if (v.tangent.x != 0 || v.tangent.y != 0 || v.tangent.z != 0) {
            Vec3d t = linear * Vec3d{v.tangent.x, v.tangent.y, v.tangent.z};
            double len = length(t);
            if (len > 0) t = t / len;
            v.tangent = {static_cast<float>(t.x), static_cast<float>(t.y), static_cast<float>(t.z), v.tangent.w};
        }
    }
    return mesh;
}

}  // namespace rasterpipe::gltf
