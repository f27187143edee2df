#include "framed_view.hpp"

#include <algorithm>

#include <rasterpipe/image/tone_mapping.hpp>
#include <rasterpipe/scene/world_bounds.hpp>

#include "scene_warnings.hpp"

namespace rasterpipe::cli {

CameraControls framedViewControls(double azimuthDegrees, double elevationDegrees) {
    CameraControls controls;
    controls.up = UpAxis::PlusY;
    controls.azimuthDegrees = azimuthDegrees;
    controls.elevationDegrees = elevationDegrees;
    return controls;
}

std::vector<Camera> turntableCameras(const Scene& scene, int frames, double elevationDegrees) {
    const WorldBounds bounds = worldBounds(scene.instances);
    const Vec3d centre = bounds.empty() ? Vec3d{0, 0, 0} : bounds.centre();
    auto position = [](const Camera& camera) {
        return Vec3d{camera.cameraToWorld.m[0][3], camera.cameraToWorld.m[1][3], camera.cameraToWorld.m[2][3]};
    };
    std::vector<Camera> framed;
    double farthest = 0;
    for (int k = 0; k < frames; ++k) {
        Scene view = scene;
        applyCameraControls(view, framedViewControls(360.0 * k / frames, elevationDegrees));
        farthest = std::max(farthest, length(position(view.camera) - centre));
        framed.push_back(view.camera);
    }
    std::vector<Camera> cameras;
    for (int k = 0; k < frames; ++k) {
        const Vec3d offset = position(framed[static_cast<std::size_t>(k)]) - centre;
        Scene view = scene;
        view.camera = framed[static_cast<std::size_t>(k)];
        CameraControls controls;
        controls.position = centre + offset * (farthest / length(offset));
        controls.focalPoint = centre;
        controls.viewUp = Vec3d{0, 1, 0};
        applyCameraControls(view, controls);
        cameras.push_back(view.camera);
    }
    return cameras;
}

Srgb8Image renderToSrgb8(const Scene& scene, const RenderOptions& options, const ShadingArguments& shading, bool withAlpha,
                         const std::string& command) {
    RenderResult result = renderScene(scene, options);
    if (!command.empty()) printRenderWarnings(command, scene, result.counts);
    LinearImage resolved = result.framebuffer.resolve();
    toneMapImage(resolved, shading.toneMapping, shading.exposureEv);
    return encodeToSrgb8(resolved, withAlpha);
}

}  // namespace rasterpipe::cli
