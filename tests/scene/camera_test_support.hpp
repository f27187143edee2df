// What the camera tests measure a camera by, through the renderer's own transforms (the
// camera's worldToEye and projection, as renderScene uses them), not through the formulas
// under test: where a world point lands in NDC, where the camera is and looks.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/scene/camera.hpp>
#include <rasterpipe/scene/primitives.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::testing {

struct Projected {
    Vec3d ndc;
    double w;  // > 0 in front of a perspective camera
};

inline Projected project(const Camera& camera, double aspect, Vec3d world) {
    Vec4d clip = camera.projection(aspect) * (camera.worldToEye() * Vec4d{world.x, world.y, world.z, 1});
    return {Vec3d{clip.x / clip.w, clip.y / clip.w, clip.z / clip.w}, clip.w};
}

// Directions and positions computed from unit vectors and sin/cos: round-off only.
inline constexpr double kVectorTolerance = 1e-12;

inline void expectVectorNear(Vec3d actual, Vec3d expected, double tolerance = kVectorTolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

inline Vec3d positionOf(const Camera& camera) {
    return {camera.cameraToWorld.m[0][3], camera.cameraToWorld.m[1][3], camera.cameraToWorld.m[2][3]};
}
inline Vec3d viewDirectionOf(const Camera& camera) {
    return -Vec3d{camera.cameraToWorld.m[0][2], camera.cameraToWorld.m[1][2], camera.cameraToWorld.m[2][2]};
}
inline Vec3d viewUpOf(const Camera& camera) {
    return {camera.cameraToWorld.m[0][1], camera.cameraToWorld.m[1][1], camera.cameraToWorld.m[2][1]};
}

// A scene of one cube whose world-space box is [lo, hi] (makeCube spans [−0.5, 0.5]³).
inline Scene boxScene(Vec3d lo, Vec3d hi, int width = 640, int height = 480) {
    Scene scene;
    scene.width = width;
    scene.height = height;
    MeshInstance cube;
    cube.mesh = std::make_shared<ObjectSpaceMesh>(makeCube());
    cube.modelToWorld = translate((lo + hi) * 0.5) * scale(hi - lo);
    scene.instances.push_back(cube);
    return scene;
}

}  // namespace rasterpipe::testing
