// glTF animation, skins and morph targets as the loader poses them, against values computed
// by hand from the keys tools/make-animation-scenes writes into scenes/animation/.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/scene/scene_file.hpp>

using namespace rasterpipe;

namespace {

std::filesystem::path scenePath(const char* name) { return std::filesystem::path(RASTERPIPE_SOURCE_DIR) / "scenes/animation" / name; }

Scene sceneAt(const char* name, double time, std::optional<std::string> animation = std::nullopt) {
    return loadSceneFile(scenePath(name), {}, AnimationChoice{animation, time});
}

void expectNear(Vec3d actual, Vec3d expected, double tolerance) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// The files store 32-bit floats (key values such as 0.6 and sin 45°, positions such as 0.2):
// each input is off by up to 6e-8 of itself, a few of them combine. Any error of the
// semantics (an unscaled tangent, a wrong weight) is of order 0.01 or more.
constexpr double kTolerance = 1e-6;
const double kCos30 = std::sqrt(3.0) / 2;

}  // namespace

TEST(GltfAnimation, CubicSplineTranslationAndRotationStepScale) {
    // Translation segment 0 (tᵈ = 1) at u = ½: h00 = h01 = ½, h10 = ⅛, h11 = −⅛:
    // ½(−1.5, 0, 0) + ⅛(0, 3, 0) + ½(0, 1, 0) − ⅛(2, 0, 0) = (−1, 0.875, 0).
    Scene scene = sceneAt("cubic_spline.gltf", 0.5);
    const Mat4d& m = scene.instances.at(0).modelToWorld;
    expectNear(transformPoint(m, Vec3d{0, 0, 0}), {-1, 0.875, 0}, kTolerance);
    // Rotation about y over [0, 2] at u = ¼ (see test_keyframe_sampler.cpp): y and w below.
    const double r = std::sqrt(0.5);
    double y = 0.140625 + 0.15625 * r - 0.046875, w = 0.84375 + 0.15625 * r, len = std::hypot(y, w);
    double angle = 2 * std::atan2(y / len, w / len);
    // The box's +x axis turned by `angle` about y, scale 1 (STEP: still the first key).
    expectNear(transformDirection(m, Vec3d{1, 0, 0}), {std::cos(angle), 0, -std::sin(angle)}, kTolerance);
    // STEP scale: 1 until t = 1.5, then 0.6; after the last key the last value holds.
    EXPECT_NEAR(length(transformDirection(sceneAt("cubic_spline.gltf", 1.49).instances[0].modelToWorld, Vec3d{0, 1, 0})), 1.0, kTolerance);
    EXPECT_NEAR(length(transformDirection(sceneAt("cubic_spline.gltf", 1.5).instances[0].modelToWorld, Vec3d{0, 1, 0})), 0.6, kTolerance);
    Scene late = sceneAt("cubic_spline.gltf", 100);
    expectNear(transformPoint(late.instances[0].modelToWorld, Vec3d{0, 0, 0}), {1.5, 0, 0}, kTolerance);
    ASSERT_TRUE(late.animation);
    EXPECT_EQ(late.animation->endTime(), 2.0);
}

TEST(GltfAnimation, SkinnedVertexIsTheWeightedBlendOfJointMatrices) {
    // At t = 0.5 the upper joint (at (0, 1, 0)) is turned 30° about z (LINEAR: slerp halfway
    // from 0° to 60°). Vertex 9 = (0.2, 1, 0) has weights ½ / ½ (in two JOINTS/WEIGHTS sets):
    // lower joint: (0.2, 1, 0); upper: (0, 1, 0) + Rz(30°)(0.2, 0, 0) = (0.2 cos 30°, 1.1, 0);
    // blend: (0.1 + 0.1 cos 30°, 1.05, 0).
    Scene scene = sceneAt("skin.gltf", 0.5);
    const MeshInstance& strip = scene.instances.at(0);
    // §3.7.3.3: the skinned node's own translation (5, 0, 0) is ignored.
    EXPECT_EQ(strip.modelToWorld, Mat4d::identity());
    expectNear(strip.mesh->vertices.at(9).position, {0.1 + 0.1 * kCos30, 1.05, 0}, kTolerance);
    // Vertex 16 = (−0.2, 2, 0) follows the upper joint alone: (0, 1, 0) + Rz(30°)(−0.2, 1, 0).
    expectNear(strip.mesh->vertices.at(16).position, {-0.2 * kCos30 - 0.5, 1 - 0.1 + kCos30, 0}, kTolerance);
    // Vertex 0 (y = 0) the lower joint alone: unmoved.
    expectNear(strip.mesh->vertices.at(0).position, {-0.2, 0, 0}, kTolerance);
    // A rotation about z keeps the normal (0, 0, 1) under the inverse transpose.
    expectNear(strip.mesh->vertices.at(9).normal, {0, 0, 1}, kTolerance);
}

TEST(GltfAnimation, MorphWeightsAnimatedAndNodeDefaults) {
    // Vertex 87 is (0.5, 0, 0): the bump displaces it by 0.6 (1 − 0.25)² = 0.3375, the wave
    // by 0.3 sin(π/2) = 0.3. At t = 1.5 the animated weights are (½, ½); the other node's
    // weights are its own (0.25, 0.75), whatever the time.
    Scene scene = sceneAt("morph.gltf", 1.5);
    EXPECT_NEAR(scene.instances.at(0).mesh->vertices.at(87).position.z, 0.5 * 0.3375 + 0.5 * 0.3, kTolerance);
    EXPECT_NEAR(scene.instances.at(1).mesh->vertices.at(87).position.z, 0.25 * 0.3375 + 0.75 * 0.3, kTolerance);
    // The centre vertex (84) at t = 1: weights (1, 0), the bump's full height.
    EXPECT_NEAR(sceneAt("morph.gltf", 1).instances.at(0).mesh->vertices.at(84).position.z, 0.6, kTolerance);
    // At t = 0 the animation's weights are 0: flat.
    EXPECT_EQ(sceneAt("morph.gltf", 0).instances.at(0).mesh->vertices.at(84).position.z, 0.0);
}

TEST(GltfAnimation, ChoosingAnAnimation) {
    EXPECT_NO_THROW(sceneAt("skin.gltf", 0.5, "bend"));
    EXPECT_NO_THROW(sceneAt("skin.gltf", 0.5, "0"));
    EXPECT_NO_THROW(sceneAt("skin.gltf", 0.5, "all"));
    try {
        sceneAt("skin.gltf", 0.5, "walk");
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("no animation 'walk'"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("0 (bend)"), std::string::npos) << error.what();
    }
}

TEST(GltfAnimation, SingularAtRestDrawnOnceScaledUp) {
    // Rest scale 0: the instance exists but holds nothing while its TM is singular (before
    // the first key at 0.5 s the first value, 0, holds); at 0.75 s the scale is ½.
    Scene early = sceneAt("pop_in.gltf", 0.25);
    ASSERT_EQ(early.instances.size(), 1u);
    EXPECT_TRUE(early.instances[0].mesh->vertices.empty());
    Scene later = sceneAt("pop_in.gltf", 0.75);
    EXPECT_EQ(later.instances[0].mesh->vertices.size(), 24u);
    EXPECT_NEAR(length(transformDirection(later.instances[0].modelToWorld, Vec3d{1, 0, 0})), 0.5, kTolerance);
    // The point light rides its node: (0, 0, 2) → (2, 0, 2) over [0, 1].
    ASSERT_EQ(later.lights.size(), 1u);
    expectNear(later.lights[0].position, {1.5, 0, 2}, kTolerance);
    expectNear(early.lights[0].position, {0.5, 0, 2}, kTolerance);
}

#include "src/gltf/gltf_deformation.hpp"

TEST(GltfDeformation, MorphThenSkinWithInverseTransposeNormals) {
    // One vertex at (1, 1, 0), normal (1, 1, 0)/√2; a target moving it by (0, 0, 2) with
    // weight ½: (1, 1, 1). Then two joints, weights ¾ / ¼: scale(2, 1, 1) and the identity;
    // blend M = diag(1.75, 1, 1): p = (1.75, 1, 1); n ∝ M⁻ᵀ n = (1/1.75, 1, 0), normalized.
    // (M n would lean the other way: (1.75, 1, 0).)
    ObjectSpaceMesh rest;
    ObjectSpaceVertex v;
    v.position = {1, 1, 0};
    v.normal = Vec3d{1, 1, 0} / std::sqrt(2.0);
    rest.vertices.push_back(v);
    gltf::PrimitiveDeformation d;
    d.vertexCount = 1;
    d.positionDeltas = {{Vec3d{0, 0, 2}}};
    d.normalDeltas = {{}};
    d.tangentDeltas = {{}};
    d.influencesPerVertex = 4;
    d.joints = {0, 1, 0, 0};
    d.weights = {0.75, 0.25, 0, 0};
    auto mesh = gltf::deformPrimitive(rest, d, {0.5}, {scale(Vec3d{2, 1, 1}), Mat4d::identity()});
    expectNear(mesh->vertices[0].position, {1.75, 1, 1}, 1e-15);
    Vec3d expected = normalize(Vec3d{1 / 1.75, 1, 0});
    expectNear(mesh->vertices[0].normal, expected, 1e-15);
}
