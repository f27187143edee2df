// glTF 2.0 animations (§3.11) read into KeyframeSamplers (animation/keyframe_sampler.hpp).
//
// Implements: choosing the animations to play (`--animation N|NAME|all`; all of them
// together by default, as viewers do), and reading every channel of those: target node and
// path (translation, rotation, scale, weights), its sampler's input (SCALAR FLOAT times,
// strictly increasing, §3.11) and output (VEC3 / VEC4 / SCALAR; float or, for rotations and
// weights, normalized integers as KHR_mesh_quantization allows), with the counts the
// interpolation implies (×3 for CUBICSPLINE) checked. Channels without a target node (for
// extensions) are skipped; a channel on a node with a matrix is an error (§3.11: "When a
// node is targeted for animation ... matrix MUST NOT be present").
// Does not implement: KHR_animation_pointer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/animation/keyframe_sampler.hpp>

namespace tinygltf {
class Model;
}

namespace rasterpipe::gltf {

enum class AnimatedProperty { Translation, Rotation, Scale, Weights };

struct AnimationChannel {
    int node = -1;
    AnimatedProperty property = AnimatedProperty::Translation;
    KeyframeSampler sampler;
};

// `selection`: absent or "all" for every animation, a number for animations[N], otherwise
// the name of one. Throws InputError naming "--animation" for an unknown one.
std::vector<AnimationChannel> readAnimationChannels(const tinygltf::Model& model,
                                                    const std::optional<std::string>& selection,
                                                    const std::string& file);

}  // namespace rasterpipe::gltf
