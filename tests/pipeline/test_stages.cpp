// Each vertex stage on its own, with matrices whose order matters, so a swapped product
// or a missing stage shows up as a wrong number.
#include <gtest/gtest.h>

#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/pipeline/eye_to_clip.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>

using namespace rasterpipe;

namespace {
ObjectSpaceMesh onePoint(Vec3d p, Vec3d n = {0, 0, 1}) {
    ObjectSpaceMesh m;
    ObjectSpaceVertex v;
    v.position = p;
    v.normal = n;
    m.vertices.push_back(v);
    return m;
}
}  // namespace

TEST(Stages, ObjectToWorldAppliesScaleThenRotateThenTranslate) {
    // M = T(10, 0, 0) · Rz(90°) · S(2, 1, 1): (1, 0, 0) → (2, 0, 0) → (0, 2, 0) → (10, 2, 0).
    Mat4d model = translate(Vec3d{10, 0, 0}) * rotateZ(std::numbers::pi / 2) * scale(Vec3d{2, 1, 1});
    WorldSpaceMesh w = transformObjectToWorld(onePoint({1, 0, 0}, {1, 1, 0}), model);
    EXPECT_NEAR(w.vertices[0].position.x, 10, 1e-14);
    EXPECT_NEAR(w.vertices[0].position.y, 2, 1e-14);
    EXPECT_FALSE(w.mirrored);
    // Normal (1, 1, 0) of the plane x + y = c, under S(2,1,1) becomes ∝ (1/2, 1, 0), then
    // rotated by 90° about z: ∝ (−1, 1/2, 0).
    Vec3d n = normalize(w.vertices[0].normal);
    EXPECT_NEAR(n.x / n.y, -2.0, 1e-14);
    EXPECT_TRUE(transformObjectToWorld(onePoint({1, 0, 0}), scale(Vec3d{1, -1, 1})).mirrored);
}

TEST(Stages, FloatPrecisionRoundsWorldPositions) {
    Mat4d far = translate(Vec3d{1e7, 0, 0});
    double exact = transformObjectToWorld(onePoint({0.3, 0, 0}), far).vertices[0].position.x;
    double rounded = transformObjectToWorld(onePoint({0.3, 0, 0}), far, Precision::Float).vertices[0].position.x;
    EXPECT_DOUBLE_EQ(exact, 1e7 + 0.3);
    EXPECT_EQ(rounded, 1e7);  // float's spacing at 1e7 is 1: the 0.3 is lost
}

TEST(Stages, WorldToEyeIsTheInverseOfTheCamera) {
    Mat4d view = lookAt(Vec3d{0, 0, 10}, Vec3d{0, 0, 0}, Vec3d{0, 1, 0});
    WorldSpaceMesh world;
    world.vertices.push_back({{1, 2, 3}, {0, 0, 1}, {1, 1, 1, 1}, {}, {}, {}});
    EyeSpaceMesh eye = transformWorldToEye(world, view);
    EXPECT_NEAR(eye.vertices[0].position.x, 1, 1e-14);
    EXPECT_NEAR(eye.vertices[0].position.y, 2, 1e-14);
    EXPECT_NEAR(eye.vertices[0].position.z, -7, 1e-14);  // 7 in front of the eye
    EXPECT_NEAR(eye.vertices[0].varyings.normal().z, 1, 1e-7);
    EXPECT_NEAR(eye.vertices[0].varyings.eyePosition().z, -7, 1e-6);
}

TEST(Stages, EyeToClipThenDivideThenScreen) {
    EyeSpaceMesh eye;
    EyeSpaceVertex v;
    v.position = {1, 1, -2};
    eye.vertices.push_back(v);
    Mat4d projection = perspective(std::numbers::pi / 2, 2.0, 1.0, 3.0);  // f = 1/tan(45°) = 1
    ClipSpaceMesh clip = projectEyeToClip(eye, projection);
    const Vec4d& c = clip.vertices[0].position;
    EXPECT_DOUBLE_EQ(c.x, 0.5);   // f/aspect · x
    EXPECT_DOUBLE_EQ(c.y, 1.0);
    EXPECT_DOUBLE_EQ(c.w, 2.0);   // −z_eye
    EXPECT_DOUBLE_EQ(c.z, (3.0 + 1.0) / (1.0 - 3.0) * -2 + 2 * 3.0 * 1.0 / (1.0 - 3.0));
    ClippedPolygon polygon;
    polygon.count = 1;
    polygon.vertices[0].vertex = clip.vertices[0];
    NdcPolygon ndc = divideByW(polygon);
    EXPECT_DOUBLE_EQ(ndc.vertices[0].ndc.x, 0.25);
    EXPECT_DOUBLE_EQ(ndc.vertices[0].ndc.y, 0.5);
    EXPECT_DOUBLE_EQ(ndc.vertices[0].inverseW, 0.5);
    ScreenVertex s = mapNdcVertexToScreen(ndc.vertices[0], Viewport{200, 100});
    EXPECT_DOUBLE_EQ(s.position.x, 125);  // (0.25 + 1) / 2 · 200
    EXPECT_DOUBLE_EQ(s.position.y, 25);   // row 0 at the top: (1 − 0.5) / 2 · 100
    EXPECT_DOUBLE_EQ(s.depth, ndc.vertices[0].ndc.z * 0.5 + 0.5);
}

TEST(Stages, ComposedModelViewEqualsTheStagesInOrder) {
    // Guards the order of the stage chain: view · model, never model · view.
    Mat4d model = translate(Vec3d{3, 0, 0}) * rotateY(0.7);
    Mat4d view = lookAt(Vec3d{1, 5, 9}, Vec3d{0, 0, 0}, Vec3d{0, 1, 0});
    Vec3d p{0.5, -0.25, 2};
    EyeSpaceMesh eye = transformWorldToEye(transformObjectToWorld(onePoint(p), model), view);
    Vec3d expected = transformPoint(view * model, p);
    Vec3d wrong = transformPoint(model * view, p);
    EXPECT_NEAR(eye.vertices[0].position.x, expected.x, 1e-13);
    EXPECT_NEAR(eye.vertices[0].position.z, expected.z, 1e-13);
    EXPECT_GT(length(expected - wrong), 0.1);
}
