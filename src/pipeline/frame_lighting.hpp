// The lights of one frame, in eye space, for each lit shader: which lights (LightSelection of
// render.hpp), the default lighting, and the environment background.
//
// Implements: Light → EyeSpaceLight (directions and positions by the view TM, the spot cone
// precomputed); the default lighting: for the Lambert shader the camera-fixed key and
// ambient lights of defaultLights(), for the metallic-roughness shader the built-in studio
// environment (built once per process); drawing an environment behind the scene.
// Does not implement: light culling (every light reaches every fragment).
#pragma once

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/math/mat4.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/environment_light.hpp>
#include <rasterpipe/scene/scene.hpp>

#include "shaders-cpu/pbr_shader.hpp"

namespace rasterpipe {

struct FrameLighting {
    std::vector<EyeSpaceLight> lambertLights;
    ShadingContext metallicRoughness;
};

// `metallicRoughnessDrawn`: some instance is drawn by the metallic-roughness shader (the
// studio environment is built only then).
FrameLighting lightFrame(const Scene& scene, LightSelection selection, const Mat4d& worldToEye,
                         bool metallicRoughnessDrawn);

std::vector<EyeSpaceLight> lightsInEyeSpace(const std::vector<Light>& lights, const Mat4d& worldToEye);

// The built-in studio environment (makeStudioEnvironment), prefiltered once per process.
const EnvironmentLight& studioEnvironment();

// Every sample of `framebuffer` set to the environment's radiance along the eye ray through
// its pixel centre (alpha 1).
void drawEnvironmentBackground(const EnvironmentLight& environment, const Camera& camera, const Mat4d& worldToEye,
                               const Mat4d& eyeToClip, Framebuffer& framebuffer);

}  // namespace rasterpipe
