#include "framed_view.hpp"

#include <rasterpipe/image/tone_mapping.hpp>

#include "scene_warnings.hpp"

namespace rasterpipe::cli {

CameraControls framedViewControls(double azimuthDegrees, double elevationDegrees) {
    CameraControls controls;
    controls.up = UpAxis::PlusY;
    controls.azimuthDegrees = azimuthDegrees;
    controls.elevationDegrees = elevationDegrees;
    return controls;
}

Srgb8Image renderToSrgb8(const Scene& scene, const RenderOptions& options, const ShadingArguments& shading, bool withAlpha,
                         const std::string& command) {
    RenderResult result = renderScene(scene, options);
    printRenderWarnings(command, scene, result.counts);
    LinearImage resolved = result.framebuffer.resolve();
    toneMapImage(resolved, shading.toneMapping, shading.exposureEv);
    return encodeToSrgb8(resolved, withAlpha);
}

}  // namespace rasterpipe::cli
