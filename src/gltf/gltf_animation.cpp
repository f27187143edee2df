#include "gltf_animation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <tiny_gltf.h>

#include <rasterpipe/io/input_error.hpp>

#include "gltf_accessor.hpp"

namespace rasterpipe::gltf {

namespace {

std::vector<std::size_t> chosenAnimations(const tinygltf::Model& model, const std::optional<std::string>& selection,
                                          const std::string& file) {
    std::vector<std::size_t> chosen;
    if (!selection || *selection == "all") {
        for (std::size_t i = 0; i < model.animations.size(); ++i) chosen.push_back(i);
        return chosen;
    }
    const std::string& wanted = *selection;
    bool numeric = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); });
    for (std::size_t i = 0; i < model.animations.size(); ++i)
        if (numeric ? std::to_string(i) == wanted : model.animations[i].name == wanted) return {i};
    std::string list;
    for (std::size_t i = 0; i < model.animations.size(); ++i)
        list += (list.empty() ? "" : ", ") + std::to_string(i) + (model.animations[i].name.empty() ? "" : " (" + model.animations[i].name + ")");
    throw InputError(file, "--animation", "no animation '" + wanted + "' in the file (" +
                                              (list.empty() ? std::string("it has none") : "it has " + list) + ")");
}

AnimatedProperty propertyOf(const std::string& path, const std::string& file, const std::string& place) {
    if (path == "translation") return AnimatedProperty::Translation;
    if (path == "rotation") return AnimatedProperty::Rotation;
    if (path == "scale") return AnimatedProperty::Scale;
    if (path == "weights") return AnimatedProperty::Weights;
    throw InputError(file, place, "expected translation, rotation, scale or weights, got \"" + path + "\"");
}

// The number of morph targets of the node's mesh (what a weights channel animates).
std::size_t morphTargetCount(const tinygltf::Model& model, int node, const std::string& file, const std::string& place) {
    int mesh = model.nodes[static_cast<std::size_t>(node)].mesh;
    if (mesh < 0 || static_cast<std::size_t>(mesh) >= model.meshes.size() || model.meshes[static_cast<std::size_t>(mesh)].primitives.empty()) {
        throw InputError(file, place, "animates the weights of a node without a mesh");
    }
    std::size_t targets = model.meshes[static_cast<std::size_t>(mesh)].primitives[0].targets.size();
    if (targets == 0) throw InputError(file, place, "animates the weights of a mesh without morph targets");
    return targets;
}

}  // namespace

std::vector<AnimationChannel> readAnimationChannels(const tinygltf::Model& model, const std::optional<std::string>& selection,
                                                    const std::string& file) {
    std::vector<AnimationChannel> channels;
    for (std::size_t a : chosenAnimations(model, selection, file)) {
        const tinygltf::Animation& animation = model.animations[a];
        const std::string animationPlace = "animations[" + std::to_string(a) + "]";
        for (std::size_t c = 0; c < animation.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = animation.channels[c];
            const std::string place = animationPlace + ".channels[" + std::to_string(c) + "]";
            if (ch.target_node < 0) continue;  // §3.11: an extension may define the target
            if (static_cast<std::size_t>(ch.target_node) >= model.nodes.size()) {
                throw InputError(file, place + ".target.node", "node " + std::to_string(ch.target_node) + " does not exist");
            }
            if (!model.nodes[static_cast<std::size_t>(ch.target_node)].matrix.empty()) {
                throw InputError(file, place + ".target.node", "an animated node must not have a matrix (§3.11)");
            }
            if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= animation.samplers.size()) {
                throw InputError(file, place + ".sampler", "sampler " + std::to_string(ch.sampler) + " does not exist");
            }
            const tinygltf::AnimationSampler& s = animation.samplers[static_cast<std::size_t>(ch.sampler)];
            const std::string samplerPlace = animationPlace + ".samplers[" + std::to_string(ch.sampler) + "]";
            AnimationChannel channel;
            channel.node = ch.target_node;
            channel.property = propertyOf(ch.target_path, file, place + ".target.path");
            KeyframeSampler& sampler = channel.sampler;
            if (s.interpolation.empty() || s.interpolation == "LINEAR") sampler.interpolation = KeyframeInterpolation::Linear;
            else if (s.interpolation == "STEP") sampler.interpolation = KeyframeInterpolation::Step;
            else if (s.interpolation == "CUBICSPLINE") sampler.interpolation = KeyframeInterpolation::CubicSpline;
            else throw InputError(file, samplerPlace + ".interpolation", "expected LINEAR, STEP or CUBICSPLINE, got \"" + s.interpolation + "\"");

            AccessorValues input = readAccessor(model, s.input, file, samplerPlace + ".input");
            if (input.components != 1 || input.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
                throw InputError(file, samplerPlace + ".input", "expected a SCALAR FLOAT accessor of key times (§3.11)");
            }
            for (double t : input.values)
                if (!std::isfinite(t)) throw InputError(file, samplerPlace + ".input", "a key time is not finite (NaN or infinity)");
            for (std::size_t k = 1; k < input.count; ++k) {
                if (!(input.values[k] > input.values[k - 1])) {
                    throw InputError(file, samplerPlace + ".input", "key times must strictly increase (§3.11); key " +
                                                                        std::to_string(k) + " does not");
                }
            }
            sampler.times = std::move(input.values);

            const std::string outputPlace = samplerPlace + ".output";
            AccessorValues output = readAccessor(model, s.output, file, outputPlace);
            const std::size_t perKey = sampler.interpolation == KeyframeInterpolation::CubicSpline ? 3 : 1;
            const std::size_t keys = sampler.times.size();
            int expectedComponents = 1;
            switch (channel.property) {
                case AnimatedProperty::Translation:
                case AnimatedProperty::Scale: expectedComponents = 3; sampler.width = 3; break;
                case AnimatedProperty::Rotation: expectedComponents = 4; sampler.width = 4; sampler.isRotation = true; break;
                case AnimatedProperty::Weights:
                    sampler.width = morphTargetCount(model, channel.node, file, place);
                    break;
            }
            if (output.components != expectedComponents) {
                throw InputError(file, outputPlace, std::string("expected a ") + (expectedComponents == 1 ? "SCALAR" : "VEC" + std::to_string(expectedComponents)) +
                                                        " accessor for " + ch.target_path);
            }
            if (output.count * static_cast<std::size_t>(output.components) != keys * perKey * sampler.width) {
                throw InputError(file, outputPlace, "has " + std::to_string(output.count) + " elements; " + std::to_string(keys) +
                                                        " keys" + (perKey == 3 ? " × 3 (in-tangent, value, out-tangent)" : "") +
                                                        (channel.property == AnimatedProperty::Weights ? " × " + std::to_string(sampler.width) + " morph targets" : "") +
                                                        " need " + std::to_string(keys * perKey * sampler.width / static_cast<std::size_t>(output.components)));
            }
            for (std::size_t i = 0; i < output.values.size(); ++i) {
                if (!std::isfinite(output.values[i])) {
                    throw InputError(file, outputPlace, "value " + std::to_string(i) + " is not finite (NaN or infinity)");
                }
            }
            sampler.values = std::move(output.values);
            channels.push_back(std::move(channel));
        }
    }
    return channels;
}

}  // namespace rasterpipe::gltf
