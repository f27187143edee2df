// The camera: where it is (a rigid camera → world TM) and how it projects.
//
// Implements: perspective (vertical field of view, optional fixed aspect ratio, near, far or
// infinite far) and orthographic (half extents xmag, ymag), matching glTF 2.0 §3.10.
// The camera looks down its own −z with +y up (right-handed, OpenGL and glTF convention).
#pragma once

#include <limits>
#include <optional>

#include <rasterpipe/math/mat4.hpp>

namespace rasterpipe {

enum class ProjectionKind { Perspective, Orthographic };

struct Camera {
    Mat4d cameraToWorld = Mat4d::identity();
    ProjectionKind kind = ProjectionKind::Perspective;
    double yfov = 0.8;                      // radians, full vertical angle (perspective)
    std::optional<double> aspectRatio;      // width / height; the viewport's when absent
    double znear = 0.1;
    double zfar = std::numeric_limits<double>::infinity();  // infinite far plane when inf
    double xmag = 1, ymag = 1;              // orthographic half extents

    // The eye → clip TM for a viewport of the given aspect ratio.
    Mat4d projection(double viewportAspect) const;
    // The world → eye TM, the rigid inverse of cameraToWorld.
    Mat4d worldToEye() const { return cameraToWorld.rigidInverse(); }
};

}  // namespace rasterpipe
