// The picture `thumbnail`, `thumbnails` and `turntable` make of a model: whatever camera the
// file has, the model is seen from a three-quarter view, framed automatically
// (scene/camera_framing.hpp: every corner of its bounds inside the picture, the tightest at
// kDefaultFramingMargin from the edge), lit and shaded as `render` lights and shades it by
// default (shading_arguments.hpp), on a transparent background.
//
// The view: glTF's front (looking along −Z, +Y up: scene/camera_controls.hpp's table), turned
// kFramedViewAzimuthDegrees about +Y and raised kFramedViewElevationDegrees, as
// `--camera-azimuth 30 --camera-elevation 20 --up +Y` would (VTK's order: azimuth, then
// elevation), so that three faces of a box show.
//
// Implements: those camera controls, and rendering a scene into 8-bit sRGB pixels (resolve,
// tone map, encode) as render and animate do.
// Does not implement: loading, writing files, the commands' options.
#pragma once

#include <string>
#include <vector>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/camera_controls.hpp>
#include <rasterpipe/scene/scene.hpp>

#include "shading_arguments.hpp"

namespace rasterpipe::cli {

inline constexpr double kFramedViewAzimuthDegrees = 30;
inline constexpr double kFramedViewElevationDegrees = 20;
// Anti-aliasing of thumbnails and turntables: 4 samples per pixel smooth the edges that a
// small picture is mostly made of, for about twice the time of 1 (measured on
// scenes/gltf/blender_like.glb at 256x256).
inline constexpr int kFramedViewSamples = 4;
// Fully transparent (linear light, straight alpha): the file manager's own background shows.
inline constexpr Vec4f kTransparentBackground{0, 0, 0, 0};

// The controls of the framed view, turned `azimuthDegrees` about +Y and raised
// `elevationDegrees`.
CameraControls framedViewControls(double azimuthDegrees = kFramedViewAzimuthDegrees,
                                  double elevationDegrees = kFramedViewElevationDegrees);

// The cameras of a turntable: `frames` views of the framed view turned 0, 360/frames, …
// degrees about +Y (the view-up before elevation, so the model turns as on a potter's wheel),
// raised `elevationDegrees`, all at one distance from the bounds' centre: the largest that
// automatic framing asks for at any of the angles, so the model neither clips nor pulses.
std::vector<Camera> turntableCameras(const Scene& scene, int frames, double elevationDegrees = kFramedViewElevationDegrees);

// Renders `scene` and encodes it to 8-bit sRGB (with alpha when `withAlpha`), tone-mapped as
// `shading` says; what the pipeline dropped is printed as `command`'s warnings
// (scene_warnings.hpp), unless `command` is empty (the frames after the first of a sequence).
Srgb8Image renderToSrgb8(const Scene& scene, const RenderOptions& options, const ShadingArguments& shading, bool withAlpha,
                         const std::string& command);

}  // namespace rasterpipe::cli
