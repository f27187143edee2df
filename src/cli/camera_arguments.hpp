// The camera options of render, animate and stages: --camera-position, --camera-focal-point,
// --camera-view-up, --camera-view-angle, --camera-azimuth, --camera-elevation, --camera-zoom,
// --camera-orthographic, --up and --orient (include/rasterpipe/scene/camera_controls.hpp and
// model_orientation.hpp say what each does).
//
// Implements: declaring and parsing them (X,Y,Z vectors, degrees), and CameraSetup, which
// works the camera and the model's turn out once, on the scene as loaded (posed at --time or
// time 0), and applies the same to every pose: the camera does not jump from frame to frame as
// an animated model's bounds change, and a camera given on the command line replaces an
// animated glTF camera.
// Does not implement: --camera N|NAME (arguments.hpp, the glTF loader).
#pragma once

#include <optional>
#include <string>

#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/scene/camera.hpp>
#include <rasterpipe/scene/camera_controls.hpp>
#include <rasterpipe/scene/scene.hpp>

#include "arguments.hpp"

namespace rasterpipe::cli {

inline constexpr const char* kCameraGroup = "Camera and model orientation";

struct CameraArguments {
    CameraControls controls;
    std::optional<std::string> orient;  // --orient SPEC
};
void addCameraOptions(CLI::App& command, CameraArguments& arguments);

// "X,Y,Z": three finite numbers. Throws InputError naming `option`.
Vec3d parseVector3(const std::string& option, const std::string& text);

class CameraSetup {
public:
    // Throws InputError for a bad --orient SPEC or camera value.
    CameraSetup(const CameraArguments& arguments, const Scene& scene);
    // The turn of --orient on the instances, the camera of the controls (when any was given).
    void apply(Scene& scene) const;

private:
    std::optional<Mat4d> turn_;
    std::optional<Camera> camera_;
};

}  // namespace rasterpipe::cli
