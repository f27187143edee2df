// JSON scene keyframe tracks (src/scene/json_animation.hpp) against hand-computed poses.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/scene/json_scene.hpp>

using namespace rasterpipe;

namespace {

Scene posed(const std::string& json, double time) {
    Scene scene = parseJsonScene(json, "test.json");
    EXPECT_TRUE(scene.animation);
    if (scene.animation) scene.animation->pose(scene, time);
    return scene;
}

std::string withTracks(const std::string& objects, const std::string& tracks, const std::string& extra = "") {
    return R"({"format": "rasterpipe-scene-1", )" + extra + R"("objects": [)" + objects + R"(], "animation": {"tracks": [)" + tracks + "]}}";
}

void expectNear(Vec3d actual, Vec3d expected, double tolerance) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

const std::string kCube = R"({"name": "box", "primitive": "cube", "transform": {"translate": [1, 0, 0], "scale": 2}})";

}  // namespace

TEST(JsonTracks, LinearTranslateKeepsTheOtherParts) {
    Scene s = posed(withTracks(kCube, R"({"target": "box", "property": "translate", "times": [0, 2], "values": [[0, 0, 0], [2, 4, 0]]})"), 0.5);
    const Mat4d& m = s.instances[0].modelToWorld;
    expectNear(transformPoint(m, Vec3d{0, 0, 0}), {0.5, 1, 0}, 1e-15);
    expectNear(transformDirection(m, Vec3d{1, 0, 0}), {2, 0, 0}, 1e-15);  // the scale 2 stays
    EXPECT_EQ(s.animation->endTime(), 2.0);
    // Clamped after the last key.
    expectNear(transformPoint(posed(withTracks(kCube, R"({"target": "box", "property": "translate", "times": [0, 2], "values": [[0, 0, 0], [2, 4, 0]]})"), 9).instances[0].modelToWorld, Vec3d{0, 0, 0}), {2, 4, 0}, 1e-15);
}

TEST(JsonTracks, FixedAnglesAgainstSlerpFromTheGimbalLock) {
    const std::string keys = R"("times": [0, 1], "values": [{"fixed-xyz": [0, 90, 0]}, {"fixed-xyz": [90, 0, 90]}])";
    // Fixed angles halfway: (45, 45, 45); Rz(45) Ry(45) Rx(45) (1, 0, 0) = (cos 45 cos 45, cos 45 sin 45, −sin 45).
    Scene fixed = posed(withTracks(kCube, R"({"target": "box", "property": "orientation", "interpolation": "fixed-angles", )" + keys + "}"), 0.5);
    expectNear(transformDirection(fixed.instances[0].modelToWorld, Vec3d{0.5, 0, 0}), {0.5, 0.5, -std::sqrt(0.5)}, 1e-12);
    // Slerp halfway: q0 = Ry(90°) = [√½, (0, √½, 0)], q1 = Rz(90°) Rx(90°) = [½, (½, ½, ½)];
    // q0 · q1 = √½, so the midpoint is (q0 + q1) / ‖q0 + q1‖ = [a, (b, a, b)] with
    // a = (√½ + ½)/n, b = ½/n, n² = 2(√½ + ½)² + ½. It sends x to (1 − 2(a² + b²),
    // 2(ab + ab), 2(b² − a²)) = (0, √½, −√½) (a² + b² = ½, 4ab = √½).
    Scene slerped = posed(withTracks(kCube, R"({"target": "box", "property": "orientation", "interpolation": "slerp", )" + keys + "}"), 0.5);
    Vec3d x = transformDirection(slerped.instances[0].modelToWorld, Vec3d{0.5, 0, 0});  // × scale 2: unit
    expectNear(x, {0, std::sqrt(0.5), -std::sqrt(0.5)}, 1e-12);
    EXPECT_GT(length(x - transformDirection(fixed.instances[0].modelToWorld, Vec3d{0.5, 0, 0})), 0.1);
}

TEST(JsonTracks, SineEaseAndArcLengthSpeed) {
    // Sine ease on a straight line: at u = ¼ the progress is (1 − cos(π/4)) / 2.
    Scene eased = posed(withTracks(kCube, R"({"target": "box", "property": "translate", "ease": "sine", "times": [0, 4], "values": [[0, 0, 0], [8, 0, 0]]})"), 1);
    EXPECT_NEAR(transformPoint(eased.instances[0].modelToWorld, Vec3d{0, 0, 0}).x, 8 * (1 - std::cos(std::numbers::pi / 4)) / 2, 1e-12);
    // The camera on a Catmull-Rom path with very uneven key timing, at arc-length speed:
    // equal time steps give equal distances (within 1 %). 400 steps: the chords then fall
    // short of the arcs by far less than 1 % even where the path bends most.
    const std::string scene = withTracks(kCube, R"({"target": "camera", "property": "position", "interpolation": "catmull-rom", "speed": "arc-length",
        "times": [0, 0.2, 3, 4], "values": [[0, 0, 5], [4, 1, 5], [6, 3, 2], [0, 2, 8]]})",
                                          R"("camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, )");
    Scene base = parseJsonScene(scene, "test.json");
    double shortest = 1e300, longest = 0;
    Vec3d previous = transformPoint(base.camera.cameraToWorld, Vec3d{0, 0, 0});
    for (int k = 1; k <= 400; ++k) {
        Scene s = base;
        s.animation->pose(s, 4.0 * k / 400);
        Vec3d p = transformPoint(s.camera.cameraToWorld, Vec3d{0, 0, 0});
        shortest = std::min(shortest, length(p - previous));
        longest = std::max(longest, length(p - previous));
        previous = p;
    }
    EXPECT_LT(longest / shortest, 1.01);
}

TEST(JsonTracks, Errors) {
    EXPECT_THROW(parseJsonScene(withTracks(kCube, R"({"target": "crate", "property": "translate", "times": [0], "values": [[0, 0, 0]]})"), "t.json"), InputError);
    EXPECT_THROW(parseJsonScene(withTracks(kCube, R"({"target": "box", "property": "orientation", "interpolation": "fixed-angles", "times": [0, 1], "values": [{"fixed-xyz": [0, 0, 0]}, {"fixed-zyx": [0, 0, 0]}]})"), "t.json"), InputError);
    EXPECT_THROW(parseJsonScene(withTracks(kCube, R"({"target": "box", "property": "translate", "times": [1, 0], "values": [[0, 0, 0], [1, 1, 1]]})"), "t.json"), InputError);
    EXPECT_THROW(parseJsonScene(withTracks(kCube, R"({"target": "box", "property": "translate", "times": [0], "values": [[0, 0, 0]]})", R"("handedness": "left", )"), "t.json"), InputError);
}
