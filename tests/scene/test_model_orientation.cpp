// --orient (include/rasterpipe/scene/model_orientation.hpp): the model turns about the centre
// of its bounds, by the rotation the SPEC names; vertices checked where the rotation puts them
// by hand.
#include <gtest/gtest.h>

#include <memory>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/scene/model_orientation.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

#include "camera_test_support.hpp"

using namespace rasterpipe;

namespace {

using rasterpipe::testing::expectVectorNear;

// Two instances: a triangle near (10, 0, 0) and one near (14, 2, 0); bounds x ∈ [9, 15],
// y ∈ [−1, 3], z ∈ [0, 0] with the vertices below, centre (12, 1, 0).
Scene twoTriangles() {
    Scene scene;
    const Vec4f white{1, 1, 1, 1};
    MeshInstance a;
    a.mesh = std::make_shared<ObjectSpaceMesh>(makeTriangle({Vec3d{-1, -1, 0}, Vec3d{1, -1, 0}, Vec3d{0, 1, 0}}, {white, white, white}));
    a.modelToWorld = translate(Vec3d{10, 0, 0});
    MeshInstance b = a;
    b.modelToWorld = translate(Vec3d{14, 2, 0});
    scene.instances = {a, b};
    return scene;
}

Vec3d worldVertex(const Scene& scene, std::size_t instance, std::size_t vertex) {
    return transformPoint(scene.instances[instance].modelToWorld, scene.instances[instance].mesh->vertices[vertex].position);
}

}  // namespace

TEST(ModelOrientation, TurnsAboutTheBoundsCentre) {
    Scene scene = twoTriangles();
    // The first triangle's apex (10, 1, 0) is (−2, 0, 0) from the centre (12, 1, 0); a quarter
    // turn about +z takes −x to −y: (12, −1, 0).
    orientModel(scene, "axis-angle:90,0,0,1");
    expectVectorNear(worldVertex(scene, 0, 2), {12, -1, 0});
    // The second's first vertex (13, 1, 0) is (1, 0, 0) from the centre: to (12, 2, 0).
    expectVectorNear(worldVertex(scene, 1, 0), {12, 2, 0});
    // The centre of the bounds stays where it was.
    WorldBounds after = worldBounds(scene.instances);
    expectVectorNear(after.centre(), {12, 1, 0});
}

TEST(ModelOrientation, EulerSpecAsTheOrientCommandReadsIt) {
    // euler-zyx:30,0,0 is 30° about z (orientation/spec.hpp); (1, 0, 0) from the centre goes to
    // (cos 30°, sin 30°, 0).
    Scene scene = twoTriangles();
    Vec3d before = worldVertex(scene, 1, 0);  // (13, 1, 0), the centre + (1, 0, 0)
    ASSERT_EQ(before.x, 13);
    orientModel(scene, "euler-zyx:30,0,0");
    expectVectorNear(worldVertex(scene, 1, 0), {12 + std::sqrt(3.0) / 2, 1 + 0.5, 0});
}

TEST(ModelOrientation, LeavesTheCameraAndLightsAlone) {
    Scene scene = twoTriangles();
    scene.camera.cameraToWorld = translate(Vec3d{1, 2, 3});
    Light light;
    light.position = {4, 5, 6};
    scene.lights.push_back(light);
    orientModel(scene, "quat:0,1,0,0");
    EXPECT_EQ(scene.camera.cameraToWorld, translate(Vec3d{1, 2, 3}));
    EXPECT_EQ(scene.lights[0].position.x, 4);
}

TEST(ModelOrientation, ABadSpecIsAnInputErrorOfTheOption) {
    Scene scene = twoTriangles();
    try {
        orientModel(scene, "euler-xxz:1,2,3");
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(error.place(), "--orient");
        EXPECT_NE(error.problem().find("xxz"), std::string::npos) << error.problem();
    }
}
