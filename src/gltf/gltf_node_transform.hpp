// A glTF node's local transform (§3.5.2 "Transformations"): its matrix, or translation,
// rotation and scale kept apart so that an animation channel (§3.11) can replace each, and
// the rigid part of a camera node's world TM (§3.10.1).
// Implements: reading and checking a node's matrix / TRS, T · R · S composition.
// Does not implement: the hierarchy (gltf_scene.cpp, gltf_animator.cpp walk it).
#pragma once

#include <string>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/vec.hpp>

namespace tinygltf {
class Node;
}

namespace rasterpipe::gltf {

struct NodeTrs {
    bool hasMatrix = false;   // then only `matrix` is used (and the node must not be animated)
    Mat4d matrix = Mat4d::identity();
    Vec3d translation{0, 0, 0};
    double rotation[4] = {0, 0, 0, 1};  // unit quaternion in glTF order x, y, z, w
    Vec3d scale{1, 1, 1};
};

// Throws InputError naming `place` ("nodes[3]") for a malformed matrix or TRS property.
NodeTrs readNodeTrs(const tinygltf::Node& node, const std::string& file, const std::string& place);

// T · R · S (or the matrix); `rotation` is normalized first (animated rotations may drift).
Mat4d composeLocalTransform(const NodeTrs& trs);

// The rigid part of a camera node's world TM: §3.10.1 says camera nodes should not scale;
// if one does, its axes are re-normalised (Gram–Schmidt) so that the view stays rigid.
Mat4d rigidPart(const Mat4d& m);

}  // namespace rasterpipe::gltf
