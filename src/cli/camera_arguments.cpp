#include "camera_arguments.hpp"

#include <sstream>

#include <rasterpipe/scene/model_orientation.hpp>

namespace rasterpipe::cli {

Vec3d parseVector3(const std::string& option, const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream stream(text);
    for (std::string part; std::getline(stream, part, ',');) parts.push_back(part);
    if (parts.size() != 3 || text.back() == ',') {
        throw InputError("", option, "expected three numbers X,Y,Z, got '" + text + "'");
    }
    return {parseDouble(option, parts[0]), parseDouble(option, parts[1]), parseDouble(option, parts[2])};
}

void addCameraOptions(CLI::App& command, CameraArguments& a) {
    CameraControls& c = a.controls;
    auto vector = [&command](const char* name, const char* description, std::optional<Vec3d>& target) {
        addValueOption(command, name, "X,Y,Z", description,
                       [&target](const std::string& option, const std::string& text) { target = parseVector3(option, text); })
            ->group(kCameraGroup);
    };
    auto number = [&command](const char* name, const char* valueName, const char* description, std::optional<double>& target) {
        addValueOption(command, name, valueName, description,
                       [&target](const std::string& option, const std::string& text) { target = parseDouble(option, text); })
            ->group(kCameraGroup);
    };
    vector("--camera-position", "where the camera is (world coordinates); without it the camera\n"
                                "is placed so that the model fits (automatic framing)", c.position);
    vector("--camera-focal-point", "the point the camera looks at (default: the model's centre)", c.focalPoint);
    vector("--camera-view-up", "which way is up in the picture (made orthogonal to the view\n"
                               "direction; default: the --up axis)", c.viewUp);
    number("--camera-view-angle", "DEG", "the vertical field of view, in (0, 180) degrees", c.viewAngleDegrees);
    number("--camera-azimuth", "DEG", "turn the camera about the view-up through the focal point", c.azimuthDegrees);
    number("--camera-elevation", "DEG", "raise the camera about its right axis through the focal point", c.elevationDegrees);
    number("--camera-zoom", "F", "magnify the picture F times (F > 0)", c.zoom);
    addFlag(command, "--camera-orthographic", "orthographic projection", c.orthographic)->group(kCameraGroup);
    addChoiceOption<UpAxis>(command, "--up", "the model's up axis: the default view-up, and the camera looks from\n"
                                             "its front (+Y: from +Z; +Z: from -Y)",
                            {{"+Y", UpAxis::PlusY}, {"-Y", UpAxis::MinusY}, {"+Z", UpAxis::PlusZ},
                             {"-Z", UpAxis::MinusZ}, {"+X", UpAxis::PlusX}, {"-X", UpAxis::MinusX}},
                            [&c](UpAxis axis) { c.up = axis; })
        ->group(kCameraGroup);
    addValueOption(command, "--orient", "SPEC",
                   "turn the model about its centre by an orientation SPEC, as\n"
                   "'rasterpipe orient' reads it (euler-zyx:30,0,0, quat:s,x,y,z, ...)",
                   [&a](const std::string&, const std::string& text) {
                       parseOrientSpec(text);  // refused here, in command-line order
                       a.orient = text;
                   })
        ->group(kCameraGroup);
}

CameraSetup::CameraSetup(const CameraArguments& arguments, const Scene& scene) {
    Scene turned = scene;
    if (arguments.orient) {
        turn_ = turnAboutBoundsCentre(scene, parseOrientSpec(*arguments.orient));
        turnModel(turned, *turn_);
    }
    if (!arguments.controls.empty()) {
        applyCameraControls(turned, arguments.controls);
        camera_ = turned.camera;
    }
}

void CameraSetup::apply(Scene& scene) const {
    if (turn_) turnModel(scene, *turn_);
    if (camera_) scene.camera = *camera_;
}

}  // namespace rasterpipe::cli
