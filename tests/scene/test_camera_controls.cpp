// Camera controls (include/rasterpipe/scene/camera_controls.hpp): each control's effect
// against positions and directions worked out by hand from VTK's definitions, measured on the
// resulting camera's own TMs.
#include <gtest/gtest.h>

#include <cmath>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/scene/camera_controls.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

#include "camera_test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::boxScene;
using rasterpipe::testing::positionOf;
using rasterpipe::testing::project;
using rasterpipe::testing::viewDirectionOf;
using rasterpipe::testing::viewUpOf;

namespace {

constexpr double kTolerance = rasterpipe::testing::kVectorTolerance;
using rasterpipe::testing::expectVectorNear;

// A scene whose camera sits at (0, 0, 10) looking down −z at a unit box about the origin.
Scene sceneWithCamera() {
    Scene scene = boxScene({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
    scene.camera.cameraToWorld = translate(Vec3d{0, 0, 10});
    return scene;
}

}  // namespace

TEST(CameraControls, NothingAskedLeavesTheCameraAlone) {
    Scene scene = sceneWithCamera();
    Camera before = scene.camera;
    applyCameraControls(scene, CameraControls{});
    EXPECT_EQ(scene.camera.cameraToWorld, before.cameraToWorld);
    EXPECT_EQ(scene.camera.yfov, before.yfov);
}

TEST(CameraControls, PositionAndFocalPointAimTheCamera) {
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.position = Vec3d{3, 4, 0};
    controls.focalPoint = Vec3d{0, 0, 0};
    controls.viewUp = Vec3d{0, 0, 1};
    applyCameraControls(scene, controls);
    expectVectorNear(positionOf(scene.camera), {3, 4, 0});
    expectVectorNear(viewDirectionOf(scene.camera), {-0.6, -0.8, 0});
    expectVectorNear(viewUpOf(scene.camera), {0, 0, 1});
    // The focal point is the centre of the picture.
    rasterpipe::testing::Projected centre = project(scene.camera, 640.0 / 480.0, {0, 0, 0});
    EXPECT_NEAR(centre.ndc.x, 0, kTolerance);
    EXPECT_NEAR(centre.ndc.y, 0, kTolerance);
}

TEST(CameraControls, ViewUpIsOrthogonalizedAgainstTheViewDirection) {
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.position = Vec3d{0, 0, 10};
    controls.focalPoint = Vec3d{0, 0, 0};
    controls.viewUp = Vec3d{0, 1, 1};  // has a component along the view direction (−z)
    applyCameraControls(scene, controls);
    expectVectorNear(viewUpOf(scene.camera), {0, 1, 0});
}

TEST(CameraControls, ViewUpParallelToTheViewDirectionIsRefused) {
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.position = Vec3d{0, 0, 10};
    controls.viewUp = Vec3d{0, 0, -3};
    try {
        applyCameraControls(scene, controls);
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_EQ(error.place(), "--camera-view-up");
    }
}

TEST(CameraControls, AzimuthTurnsAboutTheViewUpThroughTheFocalPoint) {
    // vtkCamera::Azimuth(90) from +Z, up +Y, focal point at the origin: the camera goes to +X.
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.azimuthDegrees = 90;
    applyCameraControls(scene, controls);
    expectVectorNear(positionOf(scene.camera), {10, 0, 0}, 1e-11);
    expectVectorNear(viewDirectionOf(scene.camera), {-1, 0, 0});
    expectVectorNear(viewUpOf(scene.camera), {0, 1, 0});
}

TEST(CameraControls, AzimuthOfAPitchedSceneCameraKeepsTheHorizonLevel) {
    // A scene camera at (0, 4, 10) looking at the origin (pitched down): after azimuth 90 about
    // +Y it sits at (10, 4, 0), and its right axis is still horizontal.
    Scene scene = sceneWithCamera();
    scene.camera.cameraToWorld = lookAtCameraToWorld(Vec3d{0, 4, 10}, Vec3d{0, 0, 0}, Vec3d{0, 1, 0});
    CameraControls controls;
    controls.azimuthDegrees = 90;
    applyCameraControls(scene, controls);
    expectVectorNear(positionOf(scene.camera), {10, 4, 0}, 1e-11);
    EXPECT_NEAR(scene.camera.cameraToWorld.m[1][0], 0, kTolerance);  // right axis's y
}

TEST(CameraControls, ElevationRaisesTheCameraAboutItsRightAxis) {
    // Elevation θ from +Z about −x: position (0, 10 sin θ, 10 cos θ), still aimed at the origin.
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.elevationDegrees = 30;
    applyCameraControls(scene, controls);
    expectVectorNear(positionOf(scene.camera), {0, 10 * std::sin(radians(30.0)), 10 * std::cos(radians(30.0))}, 1e-11);
    expectVectorNear(viewDirectionOf(scene.camera), {0, -std::sin(radians(30.0)), -std::cos(radians(30.0))});
    // The view-up turns with it: (0, cos θ, −sin θ).
    expectVectorNear(viewUpOf(scene.camera), {0, std::cos(radians(30.0)), -std::sin(radians(30.0))});
}

TEST(CameraControls, ElevationOfNinetyDegreesLooksStraightDown) {
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.elevationDegrees = 90;
    applyCameraControls(scene, controls);
    expectVectorNear(positionOf(scene.camera), {0, 10, 0}, 1e-11);
    expectVectorNear(viewDirectionOf(scene.camera), {0, -1, 0});
    expectVectorNear(viewUpOf(scene.camera), {0, 0, -1});
}

TEST(CameraControls, AzimuthThenElevation) {
    // Azimuth 90 (to +X), then elevation 45 about the new right axis: (10 cos 45°, 10 sin 45°, 0).
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.azimuthDegrees = 90;
    controls.elevationDegrees = 45;
    applyCameraControls(scene, controls);
    double c = 10 * std::cos(radians(45.0));
    expectVectorNear(positionOf(scene.camera), {c, c, 0}, 1e-11);
}

TEST(CameraControls, ZoomMagnifiesThePictureAboutItsCentre) {
    for (bool orthographic : {false, true}) {
        Scene scene = sceneWithCamera();
        CameraControls base;
        base.orthographic = orthographic;
        Scene reference = scene;
        applyCameraControls(reference, base);
        CameraControls zoomed = base;
        zoomed.zoom = 2.5;
        applyCameraControls(scene, zoomed);
        // A point off the axis lands 2.5 times as far from the centre of the picture.
        Vec3d point{0.3, -0.2, 0.4};
        rasterpipe::testing::Projected before = project(reference.camera, 640.0 / 480.0, point);
        rasterpipe::testing::Projected after = project(scene.camera, 640.0 / 480.0, point);
        SCOPED_TRACE(orthographic ? "orthographic" : "perspective");
        EXPECT_NEAR(after.ndc.x, 2.5 * before.ndc.x, 1e-12);
        EXPECT_NEAR(after.ndc.y, 2.5 * before.ndc.y, 1e-12);
    }
}

TEST(CameraControls, ViewAngleIsTheFullVerticalFieldOfView) {
    Scene scene = sceneWithCamera();
    CameraControls controls;
    controls.viewAngleDegrees = 60;
    applyCameraControls(scene, controls);
    // A point at 30° above the axis lands on the top edge: NDC y = 1.
    double depth = 10;
    Vec3d top{0, depth * std::tan(radians(30.0)), 0};
    EXPECT_NEAR(project(scene.camera, 640.0 / 480.0, top).ndc.y, 1, 1e-12);
}

TEST(CameraControls, OrthographicKeepsThePictureSizeAtTheFocalPoint) {
    Scene scene = sceneWithCamera();
    Scene perspective = scene;
    CameraControls controls;
    controls.orthographic = true;
    applyCameraControls(scene, controls);
    EXPECT_EQ(scene.camera.kind, ProjectionKind::Orthographic);
    // A point in the focal plane (z = 0) lands where the perspective camera put it.
    Vec3d point{0.4, 0.3, 0};
    double aspect = 640.0 / 480.0;
    EXPECT_NEAR(project(scene.camera, aspect, point).ndc.x, project(perspective.camera, aspect, point).ndc.x, 1e-12);
    EXPECT_NEAR(project(scene.camera, aspect, point).ndc.y, project(perspective.camera, aspect, point).ndc.y, 1e-12);
}

TEST(CameraControls, UpAxisChoosesTheViewUpAndTheFront) {
    struct Case {
        UpAxis axis;
        Vec3d up, direction;
    };
    const Case cases[] = {
        {UpAxis::PlusY, {0, 1, 0}, {0, 0, -1}},  {UpAxis::MinusY, {0, -1, 0}, {0, 0, -1}},
        {UpAxis::PlusZ, {0, 0, 1}, {0, 1, 0}},   {UpAxis::MinusZ, {0, 0, -1}, {0, -1, 0}},
        {UpAxis::PlusX, {1, 0, 0}, {0, 0, -1}},  {UpAxis::MinusX, {-1, 0, 0}, {0, 0, -1}},
    };
    for (const Case& c : cases) {
        Scene scene = boxScene({5, 6, 7}, {6, 8, 10});
        CameraControls controls;
        controls.up = c.axis;
        applyCameraControls(scene, controls);
        expectVectorNear(viewUpOf(scene.camera), c.up);
        expectVectorNear(viewDirectionOf(scene.camera), c.direction);
        // Framed: looking through the box's centre.
        rasterpipe::testing::Projected centre = project(scene.camera, 640.0 / 480.0, {5.5, 7, 8.5});
        EXPECT_NEAR(centre.ndc.x, 0, 1e-12);
        EXPECT_NEAR(centre.ndc.y, 0, 1e-12);
    }
}

TEST(CameraControls, FramedAfterAzimuthAndElevationAtAnyScale) {
    // Without a position, the camera is framed along the turned direction: the whole box fits,
    // the tightest corner at the margin, for a model of 1e7 units and one of 1e-4.
    for (double size : {1e7, 1e-4}) {
        Vec3d lo{size * 3, -size, size * 0.5}, hi = lo + Vec3d{size, size * 2, size * 0.5};
        Scene scene = boxScene(lo, hi);
        CameraControls controls;
        controls.up = UpAxis::PlusZ;
        controls.azimuthDegrees = 35;
        controls.elevationDegrees = 20;
        applyCameraControls(scene, controls);
        double largest = 0;
        for (const Vec3d& corner : worldBounds(scene.instances).corners()) {
            rasterpipe::testing::Projected p = project(scene.camera, 640.0 / 480.0, corner);
            EXPECT_GT(p.w, 0);
            EXPECT_GE(p.ndc.z, -1);
            EXPECT_LE(p.ndc.z, 1);
            largest = std::max({largest, std::abs(p.ndc.x), std::abs(p.ndc.y)});
        }
        EXPECT_NEAR(largest, 1 - kDefaultFramingMargin, 1e-9) << "size " << size;
    }
}

TEST(CameraControls, ParsesUpAxes) {
    EXPECT_EQ(parseUpAxis("+Y"), UpAxis::PlusY);
    EXPECT_EQ(parseUpAxis("-z"), UpAxis::MinusZ);
    EXPECT_EQ(parseUpAxis("+x"), UpAxis::PlusX);
    EXPECT_THROW(parseUpAxis("Y"), InputError);
    EXPECT_THROW(parseUpAxis("+W"), InputError);
}

TEST(CameraControls, BadValuesAreRefusedNamingTheOption) {
    struct Case {
        CameraControls controls;
        const char* option;
    };
    std::vector<Case> cases(6);
    cases[0].controls.viewAngleDegrees = 0;
    cases[0].option = "--camera-view-angle";
    cases[1].controls.viewAngleDegrees = 180;
    cases[1].option = "--camera-view-angle";
    cases[2].controls.zoom = 0;
    cases[2].option = "--camera-zoom";
    cases[3].controls.position = Vec3d{1, 2, 3};
    cases[3].controls.focalPoint = Vec3d{1, 2, 3};
    cases[3].option = "--camera-position";
    cases[4].controls.azimuthDegrees = std::nan("");
    cases[4].option = "--camera-azimuth";
    cases[5].controls.viewUp = Vec3d{0, 0, 0};
    cases[5].option = "--camera-view-up";
    for (const Case& c : cases) {
        Scene scene = sceneWithCamera();
        try {
            applyCameraControls(scene, c.controls);
            ADD_FAILURE() << c.option << ": no error";
        } catch (const InputError& error) {
            EXPECT_EQ(error.place(), c.option);
        }
    }
}
