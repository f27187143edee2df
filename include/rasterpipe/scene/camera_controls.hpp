// Camera controls as users of VTK-based viewers (f3d, ParaView) know them, applied to a
// Scene's camera: `--camera-position`, `--camera-focal-point`, `--camera-view-up`,
// `--camera-view-angle`, `--camera-azimuth`, `--camera-elevation`, `--camera-zoom`,
// `--camera-orthographic` and `--up` of render, animate and stages. Degrees at this interface.
//
// Two ways to start, then the same steps:
//   - Look-at: when a position, focal point, view-up or up axis is given. The focal point
//     defaults to the centre of the model's bounds (world_bounds.hpp), the view-up to the up
//     axis (default +Y), and without a position the camera looks from the up axis's front
//     (table below; with a view-up and no up axis, the front of the axis nearest the view-up)
//     and is placed by automatic framing (camera_framing.hpp) after azimuth and
//     elevation have turned the view direction, so the framed model fits whatever the angles.
//   - The scene's camera (its glTF or JSON camera, or the loader's default): otherwise. Its
//     focal point is taken on its view axis at the depth of the bounds' centre.
// Then:
//   1. the view-up is orthogonalized against the view direction (Gram–Schmidt, as VTK's
//      OrthogonalizeViewUp); parallel to it is an error;
//   2. azimuth: the position turns about the view-up through the focal point, by the
//      right-hand rule (vtkCamera::Azimuth: +90° from the front (+Z) moves the camera to +X);
//      starting from the scene's camera, about the up axis (+Y unless --up) instead, as the
//      view-up VTK would have been given, so that a pitched camera's horizon stays level;
//   3. elevation: the position and the view-up turn about view-up × view direction through the
//      focal point (vtkCamera::Elevation's axis, the camera's −x: positive elevation raises the
//      camera). Up to ±90° this is VTK's Elevation followed by OrthogonalizeViewUp; VTK's is
//      degenerate at ±90°, here the view-up turns with the camera and the camera goes over;
//   4. zoom F magnifies the picture F times about its centre: tan(fovY/2) / F in perspective,
//      half extents / F in orthographic (vtkCamera::Zoom divides the angle itself, which is
//      the same for small angles only).
// Orthographic without framing keeps the size of the picture at the focal point:
// ymag = focal distance · tan(fovY/2). The depth range is refitted to the model's bounds
// whenever the camera moved or changed projection (fitDepthRange).
//
//   up axis   view-up   the front: the camera looks along
//   +Y        +Y        −Z   (glTF's front view: from +Z)
//   −Y        −Y        −Z
//   +Z        +Z        +Y   (from −Y: the front view of Z-up tools)
//   −Z        −Z        −Y
//   +X        +X        −Z
//   −X        −X        −Z
//
// Problems throw InputError("", OPTION, problem), OPTION being the command-line option's
// name ("--camera-view-up"), so that the CLI reports them as usage errors (exit 2).
// Does not implement: the options' parsing (src/cli), `--camera N|NAME` (the glTF loader),
// animation: a posed scene's camera is overwritten by pose(), so these apply after it.
#pragma once

#include <optional>
#include <string_view>

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/scene/camera_framing.hpp>

namespace rasterpipe {

struct Scene;  // scene.hpp

enum class UpAxis { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };

// "+X", "-X", "+Y", "-Y", "+Z", "-Z" (either case). Throws InputError("", "--up", …).
UpAxis parseUpAxis(std::string_view text);
Vec3d upAxisVector(UpAxis axis);
// The direction the camera looks along from the axis's front (the table above).
Vec3d frontViewDirection(UpAxis axis);

struct CameraControls {
    std::optional<Vec3d> position;
    std::optional<Vec3d> focalPoint;
    std::optional<Vec3d> viewUp;
    std::optional<double> viewAngleDegrees;  // full vertical field of view, in (0, 180)
    std::optional<double> azimuthDegrees;
    std::optional<double> elevationDegrees;
    std::optional<double> zoom;              // > 0
    bool orthographic = false;
    std::optional<UpAxis> up;
    double framingMargin = kDefaultFramingMargin;  // automatic framing (camera_framing.hpp)

    // Nothing asked for: applyCameraControls leaves the camera as it is.
    bool empty() const;
};

// Applies `controls` to scene.camera, for the viewport scene.width × scene.height.
void applyCameraControls(Scene& scene, const CameraControls& controls);

}  // namespace rasterpipe
