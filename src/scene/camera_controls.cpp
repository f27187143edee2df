#include <rasterpipe/scene/camera_controls.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/math/transforms.hpp>
#include <rasterpipe/scene/scene.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

namespace rasterpipe {
namespace {

// A view-up whose component orthogonal to the view direction is shorter than this, relative
// to its length, is taken as parallel to it: its direction would be mostly round-off.
constexpr double kParallelTolerance = 1e-9;

bool isFinite(Vec3d v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Vec3d checkedVector(const std::optional<Vec3d>& v, const char* option, bool nonZero) {
    if (!isFinite(*v)) throw InputError("", option, "must be three finite numbers");
    if (nonZero && !(length(*v) > 0)) throw InputError("", option, "must not be the zero vector");
    return *v;
}

double checkedAngle(const std::optional<double>& degrees, const char* option) {
    if (!std::isfinite(*degrees)) throw InputError("", option, "must be a finite number of degrees");
    return radians(*degrees);
}

// The axis among ±X, ±Y, ±Z nearest `v` (largest component; ties to the earlier axis).
UpAxis nearestAxis(Vec3d v) {
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
        if (std::abs(v[static_cast<std::size_t>(a)]) > std::abs(v[static_cast<std::size_t>(axis)])) axis = a;
    }
    bool negative = v[static_cast<std::size_t>(axis)] < 0;
    constexpr std::array<UpAxis, 3> plus{UpAxis::PlusX, UpAxis::PlusY, UpAxis::PlusZ};
    constexpr std::array<UpAxis, 3> minus{UpAxis::MinusX, UpAxis::MinusY, UpAxis::MinusZ};
    return negative ? minus[static_cast<std::size_t>(axis)] : plus[static_cast<std::size_t>(axis)];
}

Vec3d orthogonalizedViewUp(Vec3d up, Vec3d direction) {
    Vec3d orthogonal = up - direction * dot(up, direction);
    if (!(length(orthogonal) > kParallelTolerance * length(up))) {
        throw InputError("", "--camera-view-up", "is parallel to the view direction (from the camera to the focal point)");
    }
    return normalize(orthogonal);
}

Vec3d cameraPosition(const Camera& camera) {
    return {camera.cameraToWorld.m[0][3], camera.cameraToWorld.m[1][3], camera.cameraToWorld.m[2][3]};
}
Vec3d cameraAxis(const Camera& camera, int column) {
    return {camera.cameraToWorld.m[0][column], camera.cameraToWorld.m[1][column], camera.cameraToWorld.m[2][column]};
}

}  // namespace

UpAxis parseUpAxis(std::string_view text) {
    std::string upper;
    for (char c : text) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (upper == "+X") return UpAxis::PlusX;
    if (upper == "-X") return UpAxis::MinusX;
    if (upper == "+Y") return UpAxis::PlusY;
    if (upper == "-Y") return UpAxis::MinusY;
    if (upper == "+Z") return UpAxis::PlusZ;
    if (upper == "-Z") return UpAxis::MinusZ;
    throw InputError("", "--up", "expected one of +X, -X, +Y, -Y, +Z, -Z, not '" + std::string(text) + "'");
}

Vec3d upAxisVector(UpAxis axis) {
    switch (axis) {
        case UpAxis::PlusX: return {1, 0, 0};
        case UpAxis::MinusX: return {-1, 0, 0};
        case UpAxis::PlusY: return {0, 1, 0};
        case UpAxis::MinusY: return {0, -1, 0};
        case UpAxis::PlusZ: return {0, 0, 1};
        case UpAxis::MinusZ: return {0, 0, -1};
    }
    return {0, 1, 0};
}

Vec3d frontViewDirection(UpAxis axis) {
    switch (axis) {
        case UpAxis::PlusZ: return {0, 1, 0};
        case UpAxis::MinusZ: return {0, -1, 0};
        default: return {0, 0, -1};
    }
}

bool CameraControls::empty() const {
    return !position && !focalPoint && !viewUp && !viewAngleDegrees && !azimuthDegrees && !elevationDegrees && !zoom &&
           !orthographic && !up;
}

void applyCameraControls(Scene& scene, const CameraControls& controls) {
    if (controls.empty()) return;
    if (controls.viewAngleDegrees && !(*controls.viewAngleDegrees > 0 && *controls.viewAngleDegrees < 180)) {
        throw InputError("", "--camera-view-angle", "must be more than 0 and less than 180 degrees");
    }
    if (controls.zoom && !(std::isfinite(*controls.zoom) && *controls.zoom > 0)) {
        throw InputError("", "--camera-zoom", "must be a finite number greater than 0");
    }
    const WorldBounds bounds = worldBounds(scene.instances);
    const Vec3d centre = bounds.empty() ? Vec3d{0, 0, 0} : bounds.centre();
    const double aspect = static_cast<double>(scene.width) / scene.height;
    Camera& camera = scene.camera;

    const bool lookAt = controls.position || controls.focalPoint || controls.viewUp || controls.up;
    Vec3d focal, direction, up;
    std::optional<double> focalDistance;  // unset: automatic framing places the camera
    double yfov = camera.kind == ProjectionKind::Perspective ? camera.yfov : radians(kDefaultViewAngleDegrees);
    ProjectionKind kind = camera.kind;
    if (lookAt) {
        focal = controls.focalPoint ? checkedVector(controls.focalPoint, "--camera-focal-point", false) : centre;
        Vec3d upWanted = controls.viewUp ? checkedVector(controls.viewUp, "--camera-view-up", true)
                                         : upAxisVector(controls.up.value_or(UpAxis::PlusY));
        if (controls.position) {
            Vec3d position = checkedVector(controls.position, "--camera-position", false);
            if (!(length(focal - position) > 0)) throw InputError("", "--camera-position", "is the focal point: the camera looks nowhere");
            direction = normalize(focal - position);
            focalDistance = length(focal - position);
        } else {
            direction = frontViewDirection(controls.up ? *controls.up : nearestAxis(upWanted));
        }
        up = orthogonalizedViewUp(upWanted, direction);
        kind = ProjectionKind::Perspective;
        camera.aspectRatio.reset();
    } else {
        Vec3d position = cameraPosition(camera);
        direction = -cameraAxis(camera, 2);
        up = cameraAxis(camera, 1);
        double along = dot(centre - position, direction);
        focalDistance = along > 0 ? along : (length(centre - position) > 0 ? length(centre - position) : 1.0);
        focal = position + direction * *focalDistance;
    }
    if (controls.viewAngleDegrees) yfov = radians(*controls.viewAngleDegrees);
    if (controls.orthographic) kind = ProjectionKind::Orthographic;

    if (controls.azimuthDegrees) {
        // vtkCamera::Azimuth: about the view-up as set, through the focal point. A scene's
        // camera has no view-up as set, only its (maybe pitched) y axis: the up axis stands
        // in for it, so that a level horizon stays level.
        Vec3d axis = lookAt ? up : upAxisVector(controls.up.value_or(UpAxis::PlusY));
        Mat3d turn = rotationAxisAngle3(axis, checkedAngle(controls.azimuthDegrees, "--camera-azimuth"));
        direction = normalize(turn * direction);
        up = orthogonalizedViewUp(turn * up, direction);
    }
    if (controls.elevationDegrees) {
        // vtkCamera::Elevation: about −(direction × up) = up × direction, the camera's −x.
        Mat3d turn = rotationAxisAngle3(cross(up, direction), checkedAngle(controls.elevationDegrees, "--camera-elevation"));
        direction = normalize(turn * direction);
        up = orthogonalizedViewUp(turn * up, direction);
    }

    const bool moved = lookAt || controls.azimuthDegrees || controls.elevationDegrees || kind != camera.kind;
    if (focalDistance) {
        camera.cameraToWorld = lookAtCameraToWorld(focal - direction * *focalDistance, focal, up);
        if (kind == ProjectionKind::Orthographic && (lookAt || camera.kind != ProjectionKind::Orthographic)) {
            camera.ymag = *focalDistance * std::tan(yfov / 2);
            camera.xmag = camera.ymag * camera.aspectRatio.value_or(aspect);
        }
        camera.kind = kind;
        camera.yfov = yfov;
    } else {
        FramingRequest request;
        request.focalPoint = focal;
        request.viewDirection = direction;
        request.viewUp = up;
        request.kind = kind;
        request.yfov = yfov;
        request.aspect = aspect;
        request.margin = controls.framingMargin;
        camera = frameBounds(bounds, request);
    }
    if (moved) fitDepthRange(camera, bounds);

    if (controls.zoom) {
        if (camera.kind == ProjectionKind::Perspective) {
            camera.yfov = 2 * std::atan(std::tan(camera.yfov / 2) / *controls.zoom);
        } else {
            camera.xmag /= *controls.zoom;
            camera.ymag /= *controls.zoom;
        }
    }
}

}  // namespace rasterpipe
