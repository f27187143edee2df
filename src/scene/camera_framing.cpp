#include <rasterpipe/scene/camera_framing.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>

namespace rasterpipe {
namespace {

// A box with something to frame: an empty one or one of zero size becomes a unit cube (there
// is no size to keep; any camera shows a point).
WorldBounds frameableBounds(const WorldBounds& bounds, Vec3d focalPoint) {
    Vec3d centre = bounds.empty() ? focalPoint : bounds.centre();
    if (!bounds.empty() && length(bounds.hi - bounds.lo) > 0) return bounds;
    WorldBounds unit;
    unit.add(centre - Vec3d{0.5, 0.5, 0.5});
    unit.add(centre + Vec3d{0.5, 0.5, 0.5});
    return unit;
}

}  // namespace

Camera frameBounds(const WorldBounds& bounds, const FramingRequest& request) {
    if (!(request.margin >= 0 && request.margin < 1)) {
        throw InputError("", "margin", "must be at least 0 and less than 1, not " + std::to_string(request.margin));
    }
    const WorldBounds box = frameableBounds(bounds, request.focalPoint);
    const Vec3d d = request.viewDirection;
    const Vec3d up = request.viewUp;
    const Vec3d right = cross(d, up);
    const double fill = 1 - request.margin;  // where the tightest corner lands, in NDC
    const double diagonal = length(box.hi - box.lo);

    Camera camera;
    camera.kind = request.kind;
    camera.yfov = request.yfov;
    // Corner coordinates relative to the focal point: right, up, and depth beyond it.
    double distance = -std::numeric_limits<double>::infinity();
    double halfHeight = 0;  // orthographic: the y half extent that fits every corner
    for (const Vec3d& corner : box.corners()) {
        Vec3d v = corner - request.focalPoint;
        double x = std::abs(dot(v, right)), y = std::abs(dot(v, up)), beyond = dot(v, d);
        if (request.kind == ProjectionKind::Perspective) {
            // depth = distance + beyond; |x| ≤ fill·tanX·depth and |y| ≤ fill·tanY·depth.
            double tanY = std::tan(request.yfov / 2), tanX = tanY * request.aspect;
            distance = std::max({distance, x / (fill * tanX) - beyond, y / (fill * tanY) - beyond});
        } else {
            halfHeight = std::max({halfHeight, y / fill, x / (fill * request.aspect)});
        }
        // Every corner in front of the camera, a thousandth of the box's size at least (only a
        // field of view near 180° makes this the deciding constraint).
        distance = std::max(distance, -beyond + 1e-3 * diagonal);
    }
    if (request.kind == ProjectionKind::Orthographic) {
        // Any distance shows the same picture; a box's size away keeps the near plane clear.
        distance += diagonal;
        camera.ymag = halfHeight;
        camera.xmag = halfHeight * request.aspect;
    }
    camera.cameraToWorld = lookAtCameraToWorld(request.focalPoint - d * distance, request.focalPoint, up);
    fitDepthRange(camera, box);
    return camera;
}

void fitDepthRange(Camera& camera, const WorldBounds& bounds) {
    if (bounds.empty()) return;
    const Vec3d position{camera.cameraToWorld.m[0][3], camera.cameraToWorld.m[1][3], camera.cameraToWorld.m[2][3]};
    const Vec3d forward = -Vec3d{camera.cameraToWorld.m[0][2], camera.cameraToWorld.m[1][2], camera.cameraToWorld.m[2][2]};
    double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
    for (const Vec3d& corner : bounds.corners()) {
        double depth = dot(corner - position, forward);
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    if (!(farthest > 0)) return;
    camera.znear = nearest > 0 ? nearest / 2 : farthest * 1e-4;
    camera.zfar = farthest * 1.5;
}

}  // namespace rasterpipe
