// Automatic framing (include/rasterpipe/scene/camera_framing.hpp) at any scale and position:
// every corner of the bounds projects inside the viewport, through the camera's own
// projection and view TMs, and the tightest one lands exactly at the stated margin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/scene/camera_framing.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

#include "camera_test_support.hpp"

using namespace rasterpipe;
using rasterpipe::testing::project;
using rasterpipe::testing::boxScene;

namespace {

WorldBounds box(Vec3d lo, Vec3d hi) {
    WorldBounds b;
    b.add(lo);
    b.add(hi);
    return b;
}

struct FitReport {
    double largest = 0;        // the largest |NDC x| or |NDC y| over the corners
    bool allInFront = true;    // w > 0 (perspective) for every corner
    bool allWithinDepth = true;  // NDC z in [−1, 1]: not cut by the near or far plane
};

FitReport measureFit(const Camera& camera, const WorldBounds& bounds, double aspect) {
    FitReport report;
    for (const Vec3d& corner : bounds.corners()) {
        rasterpipe::testing::Projected p = project(camera, aspect, corner);
        report.largest = std::max({report.largest, std::abs(p.ndc.x), std::abs(p.ndc.y)});
        if (camera.kind == ProjectionKind::Perspective && !(p.w > 0)) report.allInFront = false;
        if (!(p.ndc.z >= -1 && p.ndc.z <= 1)) report.allWithinDepth = false;
    }
    return report;
}

// The cases the issue names (a model of 1e7 units, one of 1e-4 units, off the origin), each
// from several directions, in both projections and at three aspect ratios.
struct FramingCase {
    std::string name;
    Vec3d lo, hi;
};

const FramingCase kCases[] = {
    {"unit box at the origin", {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}},
    {"1e7 units", {-0.5e7, -0.2e7, -0.3e7}, {0.5e7, 0.2e7, 0.3e7}},
    {"1e-4 units", {-0.5e-4, -0.25e-4, -0.1e-4}, {0.5e-4, 0.25e-4, 0.1e-4}},
    {"1e7 units, 1e8 off the origin", {1e8, -2e8, 3e8}, {1e8 + 1e7, -2e8 + 4e6, 3e8 + 2e6}},
    {"1e-4 units, 1e3 off the origin", {1000, 2000, -3000}, {1000 + 1e-4, 2000 + 2e-4, -3000 + 5e-5}},
    {"flat plate", {-2, -2, 0}, {2, 2, 0}},
};

// The fit is solved exactly, relative to the focal point; what is left is the round-off of the
// coordinates themselves: doubles of magnitude |p| carry an error of |p|·2⁻⁵², which in NDC is
// that over the box's size (a few operations each: ×100). 1e-9 at least: far below a pixel.
double roundOffTolerance(const FramingCase& c) {
    double magnitude = std::max(maxAbsComponent(c.lo), maxAbsComponent(c.hi));
    double size = maxAbsComponent(c.hi - c.lo);
    return std::max(1e-9, 100 * std::numeric_limits<double>::epsilon() * magnitude / size);
}

// Directions and ups: the front, a diagonal, looking straight down.
struct View {
    Vec3d direction, up;
};
const View kViews[] = {
    {{0, 0, -1}, {0, 1, 0}},
    {normalize(Vec3d{-1, -1, -1}), normalize(Vec3d{-1, 2, -1})},  // up ⟂ direction: (−1,2,−1)·(−1,−1,−1) = 0
    {{0, -1, 0}, {0, 0, -1}},
};

}  // namespace

TEST(CameraFraming, EveryCornerInsideAndTheTightestAtTheMargin) {
    for (const FramingCase& c : kCases) {
        const WorldBounds bounds = box(c.lo, c.hi);
        for (const View& view : kViews) {
            for (ProjectionKind kind : {ProjectionKind::Perspective, ProjectionKind::Orthographic}) {
                for (double aspect : {1.0, 4.0 / 3.0, 0.5}) {
                    for (double margin : {0.0, 0.05, 0.25}) {
                        FramingRequest request;
                        request.focalPoint = bounds.centre();
                        request.viewDirection = view.direction;
                        request.viewUp = view.up;
                        request.kind = kind;
                        request.aspect = aspect;
                        request.margin = margin;
                        Camera camera = frameBounds(bounds, request);
                        FitReport fit = measureFit(camera, bounds, aspect);
                        SCOPED_TRACE(c.name + (kind == ProjectionKind::Perspective ? ", perspective" : ", orthographic") +
                                     ", aspect " + std::to_string(aspect) + ", margin " + std::to_string(margin) +
                                     ", direction " + std::to_string(view.direction.x) + "," +
                                     std::to_string(view.direction.y) + "," + std::to_string(view.direction.z));
                        EXPECT_TRUE(fit.allInFront);
                        EXPECT_TRUE(fit.allWithinDepth);
                        EXPECT_NEAR(fit.largest, 1 - margin, roundOffTolerance(c));
                    }
                }
            }
        }
    }
}

TEST(CameraFraming, AFocalPointOffTheCentreStillShowsEveryCorner) {
    const WorldBounds bounds = box({-1, -1, -1}, {3, 1, 1});
    FramingRequest request;
    request.focalPoint = {2.5, 0.5, 0};
    Camera camera = frameBounds(bounds, request);
    FitReport fit = measureFit(camera, bounds, request.aspect);
    EXPECT_TRUE(fit.allInFront);
    EXPECT_NEAR(fit.largest, 1 - request.margin, 1e-9);
    // The focal point projects to the centre of the picture.
    rasterpipe::testing::Projected focal = project(camera, request.aspect, request.focalPoint);
    EXPECT_NEAR(focal.ndc.x, 0, 1e-12);
    EXPECT_NEAR(focal.ndc.y, 0, 1e-12);
}

TEST(CameraFraming, WorldBoundsOfASceneAreItsVerticesThroughTheirModelTms) {
    Scene scene = boxScene({1e7, -3, 2}, {1e7 + 5, 4, 2.5});
    WorldBounds bounds = worldBounds(scene.instances);
    EXPECT_EQ(bounds.lo.x, 1e7);
    EXPECT_EQ(bounds.lo.y, -3);
    EXPECT_EQ(bounds.lo.z, 2);
    EXPECT_EQ(bounds.hi.x, 1e7 + 5);
    EXPECT_EQ(bounds.hi.y, 4);
    EXPECT_EQ(bounds.hi.z, 2.5);
    EXPECT_TRUE(worldBounds({}).empty());
}

TEST(CameraFraming, AnEmptyOrPointBoxFramesAUnitCube) {
    FramingRequest request;
    request.focalPoint = {10, 0, 0};
    WorldBounds point = box({10, 0, 0}, {10, 0, 0});
    Camera camera = frameBounds(point, request);
    WorldBounds unit = box({9.5, -0.5, -0.5}, {10.5, 0.5, 0.5});
    EXPECT_NEAR(measureFit(camera, unit, request.aspect).largest, 1 - request.margin, 1e-9);
    Camera fromEmpty = frameBounds(WorldBounds{}, request);
    EXPECT_NEAR(measureFit(fromEmpty, unit, request.aspect).largest, 1 - request.margin, 1e-9);
}

TEST(CameraFraming, AMarginOutsideZeroToOneIsRefused) {
    FramingRequest request;
    for (double margin : {-0.1, 1.0, std::nan("")}) {
        request.margin = margin;
        EXPECT_THROW(frameBounds(box({0, 0, 0}, {1, 1, 1}), request), InputError);
    }
}
