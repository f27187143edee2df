#include "gltf_animator.hpp"

#include <algorithm>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>

namespace rasterpipe::gltf {

struct GltfAnimator::Data {
    struct Node {
        NodeTrs rest;
        int parent = -1;
        std::vector<double> restWeights;  // morph weights: node's, else mesh's, else zeros
    };
    struct Instance {
        std::size_t index = 0;  // in Scene::instances
        int node = -1;
        std::shared_ptr<const ObjectSpaceMesh> rest;
        std::shared_ptr<const PrimitiveDeformation> deformation;  // null: rigid
        int skin = -1;
    };
    std::vector<Node> nodes;
    std::vector<AnimationChannel> channels;
    std::vector<Skin> skins;
    std::vector<Instance> instances;
    std::vector<int> lightNodes;  // per Scene::lights entry
    double endTime = 0;
};

namespace {

// The pose of every node at one time.
struct NodePoses {
    std::vector<NodeTrs> locals;
    std::vector<std::vector<double>> weights;
    std::vector<Mat4d> worlds;
    std::vector<char> worldKnown;
};

const Mat4d& worldOf(const GltfAnimator::Data& data, NodePoses& poses, int node) {
    // Walk up to the first node whose world TM is known (or a root), then down again.
    std::vector<int> chain;
    for (int n = node; n >= 0 && !poses.worldKnown[static_cast<std::size_t>(n)]; n = data.nodes[static_cast<std::size_t>(n)].parent) {
        chain.push_back(n);
        if (chain.size() > data.nodes.size()) throw InputError("", "nodes", "the node hierarchy has a cycle (§3.5.3)");
    }
    for (std::size_t k = chain.size(); k-- > 0;) {
        const std::size_t n = static_cast<std::size_t>(chain[k]);
        const int parent = data.nodes[n].parent;
        Mat4d local = composeLocalTransform(poses.locals[n]);
        poses.worlds[n] = parent >= 0 ? poses.worlds[static_cast<std::size_t>(parent)] * local : local;
        poses.worldKnown[n] = 1;
    }
    return poses.worlds[static_cast<std::size_t>(node)];
}

NodePoses sampleNodes(const GltfAnimator::Data& data, double time) {
    NodePoses poses;
    const std::size_t n = data.nodes.size();
    poses.locals.resize(n);
    poses.weights.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        poses.locals[i] = data.nodes[i].rest;
        poses.weights[i] = data.nodes[i].restWeights;
    }
    std::vector<double> value;
    for (const AnimationChannel& c : data.channels) {
        value.resize(c.sampler.width);
        sampleKeyframes(c.sampler, time, value.data());
        NodeTrs& local = poses.locals[static_cast<std::size_t>(c.node)];
        switch (c.property) {
            case AnimatedProperty::Translation: local.translation = {value[0], value[1], value[2]}; break;
            case AnimatedProperty::Scale: local.scale = {value[0], value[1], value[2]}; break;
            case AnimatedProperty::Rotation: std::copy_n(value.begin(), 4, local.rotation); break;
            case AnimatedProperty::Weights: poses.weights[static_cast<std::size_t>(c.node)] = value; break;
        }
    }
    poses.worlds.resize(n);
    poses.worldKnown.assign(n, 0);
    return poses;
}

}  // namespace

double GltfAnimator::endTime() const { return data_->endTime; }

namespace {

void poseInstancesWith(const GltfAnimator::Data& data, NodePoses& poses, std::vector<MeshInstance>& instances) {
    static const std::shared_ptr<const ObjectSpaceMesh> kNothing = std::make_shared<ObjectSpaceMesh>();
    std::vector<Mat4d> jointMatrices;
    for (const GltfAnimator::Data::Instance& item : data.instances) {
        MeshInstance& instance = instances[item.index];
        const std::size_t node = static_cast<std::size_t>(item.node);
        if (item.skin >= 0) {
            // jointMatrix[j] = world(joint j) · inverseBindMatrix[j] (§3.7.3.3).
            const Skin& skin = data.skins[static_cast<std::size_t>(item.skin)];
            jointMatrices.resize(skin.joints.size());
            for (std::size_t j = 0; j < skin.joints.size(); ++j)
                jointMatrices[j] = worldOf(data, poses, skin.joints[j]) * skin.inverseBind[j];
            instance.mesh = deformPrimitive(*item.rest, *item.deformation, poses.weights[node], jointMatrices);
            instance.modelToWorld = Mat4d::identity();
            continue;
        }
        const Mat4d& world = worldOf(data, poses, item.node);
        instance.modelToWorld = world;
        if (world.upperLeft3x3().determinant() == 0) {
            instance.mesh = kNothing;
        } else if (item.deformation) {
            instance.mesh = deformPrimitive(*item.rest, *item.deformation, poses.weights[node], {});
        } else {
            instance.mesh = item.rest;
        }
    }
}

}  // namespace

void GltfAnimator::poseInstances(std::vector<MeshInstance>& instances, double time) const {
    NodePoses poses = sampleNodes(*data_, time);
    poseInstancesWith(*data_, poses, instances);
}

void GltfAnimator::pose(Scene& scene, double time) const {
    NodePoses poses = sampleNodes(*data_, time);
    poseInstancesWith(*data_, poses, scene.instances);
    if (cameraNode_ >= 0) scene.camera.cameraToWorld = rigidPart(worldOf(*data_, poses, cameraNode_));
    // The loader's lights, in its order (KHR_lights_punctual: origin and −z of the node).
    for (std::size_t i = 0; i < data_->lightNodes.size() && i < scene.lights.size(); ++i) {
        const Mat4d& world = worldOf(*data_, poses, data_->lightNodes[i]);
        Light& light = scene.lights[i];
        light.position = transformPoint(world, Vec3d{0, 0, 0});
        Vec3d direction = transformDirection(world, Vec3d{0, 0, -1});
        if (length(direction) > 0) light.direction = normalize(direction);
    }
}

std::shared_ptr<const GltfAnimator> buildGltfAnimator(const tinygltf::Model& model, const std::vector<MeshInstance>& instances,
                                                      const std::vector<InstanceSource>& sources,
                                                      const std::vector<int>& lightNodes,
                                                      const std::optional<std::string>& animationSelection,
                                                      const std::string& file, std::vector<std::string>& warnings) {
    auto data = std::make_shared<GltfAnimator::Data>();
    data->channels = readAnimationChannels(model, animationSelection, file);
    data->lightNodes = lightNodes;
    for (const AnimationChannel& c : data->channels) data->endTime = std::max(data->endTime, c.sampler.endTime());

    const std::size_t n = model.nodes.size();
    data->nodes.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const tinygltf::Node& node = model.nodes[i];
        const std::string place = "nodes[" + std::to_string(i) + "]";
        data->nodes[i].rest = readNodeTrs(node, file, place);
        for (int child : node.children)
            if (child >= 0 && static_cast<std::size_t>(child) < n && data->nodes[static_cast<std::size_t>(child)].parent < 0)
                data->nodes[static_cast<std::size_t>(child)].parent = static_cast<int>(i);
        if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) < model.meshes.size()) {
            const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
            const std::size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
            for (std::size_t p = 1; p < mesh.primitives.size(); ++p) {
                if (mesh.primitives[p].targets.size() != targets) {
                    throw InputError(file, "meshes[" + std::to_string(node.mesh) + "]",
                                     "every primitive must have the same number of morph targets (§3.7.2.2)");
                }
            }
            const std::vector<double>& weights = !node.weights.empty() ? node.weights : mesh.weights;
            if (!weights.empty() && weights.size() != targets) {
                throw InputError(file, node.weights.empty() ? "meshes[" + std::to_string(node.mesh) + "].weights" : place + ".weights",
                                 "has " + std::to_string(weights.size()) + " weights for " + std::to_string(targets) + " morph targets");
            }
            data->nodes[i].restWeights = weights.empty() ? std::vector<double>(targets, 0.0) : weights;
        }
    }
    std::vector<int> skinIndex(model.skins.size(), -1);
    bool deforms = false;
    for (std::size_t k = 0; k < instances.size(); ++k) {
        const InstanceSource& source = sources[k];
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(source.node)];
        const tinygltf::Primitive& primitive = model.meshes[static_cast<std::size_t>(source.mesh)].primitives[static_cast<std::size_t>(source.primitive)];
        GltfAnimator::Data::Instance item;
        item.index = k;
        item.node = source.node;
        item.rest = instances[k].mesh;
        std::size_t jointCount = 0;
        if (node.skin >= 0) {
            if (static_cast<std::size_t>(node.skin) >= model.skins.size()) {
                throw InputError(file, "nodes[" + std::to_string(source.node) + "].skin", "skin " + std::to_string(node.skin) + " does not exist");
            }
            int& s = skinIndex[static_cast<std::size_t>(node.skin)];
            if (s < 0) {
                s = static_cast<int>(data->skins.size());
                data->skins.push_back(readSkin(model, node.skin, file));
            }
            jointCount = data->skins[static_cast<std::size_t>(s)].joints.size();
            item.skin = s;
        }
        const std::string place = "meshes[" + std::to_string(source.mesh) + "].primitives[" + std::to_string(source.primitive) + "]";
        // The mesh reader drops vertices with non-finite values (gltf_geometry.hpp); then the
        // accessors' elements no longer line up with the mesh's vertices.
        const int positions = primitive.attributes.count("POSITION") ? primitive.attributes.at("POSITION") : -1;
        const bool verticesDropped = positions >= 0 && static_cast<std::size_t>(positions) < model.accessors.size() &&
                                     model.accessors[static_cast<std::size_t>(positions)].count != item.rest->vertices.size();
        if ((!primitive.targets.empty() || jointCount > 0) && verticesDropped) {
            warnings.push_back(file + ": " + place + ": vertices with non-finite values were dropped, so its skin and morph "
                                                     "targets cannot be applied; it is drawn undeformed at its node");
            item.skin = -1;
        } else if (!primitive.targets.empty() || jointCount > 0) {
            auto deformation = std::make_shared<PrimitiveDeformation>(
                readPrimitiveDeformation(model, primitive, item.rest->vertices.size(), jointCount, file, place));
            // A skin on a primitive without JOINTS_0 leaves it rigid, at its node (§3.7.3.3
            // requires them; drawing it unskinned is the lenient reading).
            if (!deformation->isSkinned()) item.skin = -1;
            if (deformation->targetCount() > 0 || deformation->isSkinned()) {
                item.deformation = std::move(deformation);
                deforms = true;
            }
        }
        data->instances.push_back(std::move(item));
    }
    // The loader keeps singular instances when an animation or a skin may need them; posing
    // hides them while they are singular.
    bool anySingular = std::any_of(instances.begin(), instances.end(),
                                   [](const MeshInstance& i) { return i.modelToWorld.upperLeft3x3().determinant() == 0; });
    if (data->channels.empty() && !deforms && !anySingular) return nullptr;
    return std::make_shared<GltfAnimator>(std::move(data), -1);
}

}  // namespace rasterpipe::gltf
