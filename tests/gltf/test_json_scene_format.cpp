// The JSON scene format's additions for glTF (docs/scene-format.md): glTF includes, units,
// the look-at orientation, handedness with included models, and key-path errors.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/json_scene.hpp>

namespace rasterpipe {
namespace {

const std::string kDir = std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/json/";

std::string placeOf(const std::string& text) {
    try {
        parseJsonScene(text, kDir + "inline.json");
    } catch (const InputError& error) {
        return error.place();
    }
    return "(accepted)";
}

TEST(JsonSceneFormat, LeftHandedSceneRendersAsItsMirroredRightHandedTwin) {
    Srgb8Image left = encodeToSrgb8(renderScene(loadJsonScene(kDir + "handedness_left.json")).framebuffer.resolve(), false);
    Srgb8Image right = encodeToSrgb8(renderScene(loadJsonScene(kDir + "handedness_right.json")).framebuffer.resolve(), false);
    ASSERT_EQ(left.bytes.size(), right.bytes.size());
    std::size_t differing = 0;
    int worst = 0;
    for (std::size_t i = 0; i < left.bytes.size(); i += 3) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(left.bytes[i + c] - right.bytes[i + c]));
        worst = std::max(worst, d);
        if (d > 0) ++differing;
    }
    // The twin's rotations are written with negated angles instead of being mirrored (S·R·S),
    // so the two compute the same matrices by different roundings: one 8-bit step on at most
    // 0.1 % of pixels is rounding; anything more is a handedness bug.
    EXPECT_LE(worst, 1);
    EXPECT_LE(100.0 * differing / (left.bytes.size() / 3), 0.1);
}

TEST(JsonSceneFormat, GltfIncludesAreScaledFromMetresIntoSceneUnits) {
    Scene scene = loadJsonScene(std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/gltf_include.json");
    // unlit.gltf has 4 instances, hierarchy 5, lights 3; then the floor.
    ASSERT_EQ(scene.instances.size(), 13u);
    // Scene in centimetres: 1 m of the glTF is 100 units, times the include's scale 0.5.
    const Mat4d& first = scene.instances[0].modelToWorld;
    EXPECT_NEAR(first.upperLeft3x3().determinant(), std::pow(50.0, 3), 1e-6);
    // A glTF declared in inches: 2.54 cm per unit.
    const Mat4d& inches = scene.instances[9].modelToWorld;
    EXPECT_NEAR(std::cbrt(inches.upperLeft3x3().determinant()), 2.54, 1e-9);
    // A primitive object declared in metres in a centimetre scene: the floor is 800 × 400 units.
    const Mat4d& floor = scene.instances[12].modelToWorld;
    EXPECT_NEAR(floor.m[0][0], 800, 1e-9);
    EXPECT_NEAR(floor.m[2][2], 400, 1e-9);
    // KHR_lights_punctual of the included lights.gltf join the scene's two lights.
    EXPECT_EQ(scene.lights.size(), 4u);
}

TEST(JsonSceneFormat, LookAtTurnsMinusZTowardsTheTarget) {
    Scene scene = parseJsonScene(R"({"objects": [{"primitive": "cube",
        "transform": {"translate": [1, 2, 3], "orientation": {"look-at": {"target": [1, 2, -7], "up": [0, 1, 0]}}}},
        {"primitive": "cube", "transform": {"translate": [0, 0, 0], "orientation": {"look-at": {"target": [5, 0, 0]}}}}]})",
                                 kDir + "inline.json");
    // Looking down −z already: the identity rotation.
    const Mat4d& a = scene.instances[0].modelToWorld;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.m[r][c], r == c ? 1 : 0, 1e-12);
    // Looking at +x: the object's −z maps to +x, so its +z column is −x.
    const Mat4d& b = scene.instances[1].modelToWorld;
    EXPECT_NEAR(b.m[0][2], -1, 1e-12);
    EXPECT_NEAR(b.m[1][1], 1, 1e-12);
}

TEST(JsonSceneFormat, ErrorsNameTheKeyPath) {
    EXPECT_EQ(placeOf(R"({"objects": [{"primitive": "cube"}, {"primitive": "cube",
        "transform": {"orientation": {"euler-xyz": [0, 90]}}}]})"),
              "objects[1].transform.orientation.euler-xyz");
    EXPECT_EQ(placeOf(R"({"objects": [{"primitive": "cube", "transform": {"orientation": {"look-at": {"target": [0, 0, 0]}}}}]})"),
              "objects[0].transform.orientation.look-at.target");
    EXPECT_EQ(placeOf(R"({"units": "furlongs"})"), "units");
    EXPECT_EQ(placeOf(R"({"objects": [{"gltf": "../gltf/bad/index_beyond_vertices.gltf"}]})"), "objects[0].gltf");
    EXPECT_EQ(placeOf(R"({"objects": [{"gltf": "../gltf/unlit.gltf", "color": "#ffffff"}]})"), "objects[0].color");
    EXPECT_EQ(placeOf(R"({"objects": [{"gltf": "../gltf/unlit.gltf", "primitive": "cube"}]})"), "objects[0]");
    EXPECT_EQ(placeOf("{\n  \"objects\": [,]\n}"), "line 2, column 15");
    // The message of an include error names the element inside the glTF file too.
    try {
        parseJsonScene(R"({"objects": [{"gltf": "bad/index_beyond_vertices.gltf"}]})",
                       std::string(RASTERPIPE_SOURCE_DIR) + "/scenes/gltf/inline.json");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("meshes[0].primitives[0].indices"), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace rasterpipe
