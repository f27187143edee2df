// Automatic framing: a camera that shows all of a model, whatever its size or position.
//
// Given where the camera looks through (the focal point), from which direction and with which
// way up, frameBounds places the camera on the line through the focal point so that every
// corner of the model's world-space bounding box (world_bounds.hpp) projects inside the
// viewport, and the tightest one exactly `margin` short of the edge: at NDC |x| or |y| =
// 1 − margin, the margin being the fraction of the viewport's half-width (or half-height)
// left free on that side. Perspective: the distance is the smallest at which each corner q
// satisfies |x_q| ≤ (1 − m)·tan(fovX/2)·depth_q and |y_q| ≤ (1 − m)·tan(fovY/2)·depth_q,
// linear in the distance, so solved exactly corner by corner. Orthographic: the half extents
// are the largest |x_q|, |y_q| / (1 − m) (the wider one decides, at the viewport's aspect).
// Everything is computed relative to the focal point, in double: a model of 10⁷ units far
// from the origin frames as well as one of 10⁻⁴ (tests/scene/test_camera_framing.cpp).
//
// Does not implement: fitting the mesh itself (a box's corners are a conservative stand-in,
// so a sphere leaves more than the margin free), or keeping a fit under later zoom.
#pragma once

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/scene/camera.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

namespace rasterpipe {

// The default margin: 5% of the viewport's half extent free beside the tightest corner.
inline constexpr double kDefaultFramingMargin = 0.05;
// The vertical field of view of a framed camera unless one is asked for (as the glTF
// loader's default camera), degrees.
inline constexpr double kDefaultViewAngleDegrees = 40.0;

struct FramingRequest {
    Vec3d focalPoint{0, 0, 0};
    Vec3d viewDirection{0, 0, -1};  // unit, from the camera toward the focal point
    Vec3d viewUp{0, 1, 0};          // unit and orthogonal to viewDirection
    ProjectionKind kind = ProjectionKind::Perspective;
    double yfov = radians(kDefaultViewAngleDegrees);  // radians, perspective
    double aspect = 1;  // viewport width / height
    double margin = kDefaultFramingMargin;  // in [0, 1)
};

// The framed camera (no fixed aspect ratio: it follows the viewport's, which must be
// `request.aspect`). An empty `bounds` frames a unit cube about the focal point, a box of
// zero size a unit cube about that point. Throws InputError("", "margin", …) for a margin
// outside [0, 1).
Camera frameBounds(const WorldBounds& bounds, const FramingRequest& request);

// Sets camera.znear and camera.zfar from the depths of the box's corners along its view
// direction, so that the whole box lies between them: near at half the nearest depth (or,
// when the camera is inside the box, 10⁻⁴ of the farthest), far at 1.5 times the farthest.
// Leaves them alone when the whole box is behind the camera.
void fitDepthRange(Camera& camera, const WorldBounds& bounds);

}  // namespace rasterpipe
