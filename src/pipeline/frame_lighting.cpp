#include "frame_lighting.hpp"

#include <cmath>

#include <rasterpipe/parallel/parallel_for.hpp>

namespace rasterpipe {

std::vector<EyeSpaceLight> lightsInEyeSpace(const std::vector<Light>& lights, const Mat4d& worldToEye) {
    std::vector<EyeSpaceLight> out;
    for (const Light& light : lights) {
        EyeSpaceLight e;
        e.intensity = light.color * light.intensity;
        e.range = static_cast<float>(light.range);
        switch (light.kind) {
            case Light::Kind::Ambient: e.kind = EyeSpaceLight::Kind::Ambient; break;
            case Light::Kind::Directional:
                e.kind = EyeSpaceLight::Kind::Directional;
                e.towardsLight = Vec3f(normalize(-transformDirection(worldToEye, light.direction)));
                break;
            case Light::Kind::Point:
                e.kind = EyeSpaceLight::Kind::Point;
                e.position = Vec3f(transformPoint(worldToEye, light.position));
                break;
            case Light::Kind::Spot:
                e.kind = EyeSpaceLight::Kind::Spot;
                e.position = Vec3f(transformPoint(worldToEye, light.position));
                e.spotDirection = Vec3f(normalize(transformDirection(worldToEye, light.direction)));
                setSpotCone(e, static_cast<float>(light.innerConeAngle), static_cast<float>(light.outerConeAngle));
                break;
        }
        out.push_back(e);
    }
    return out;
}

const EnvironmentLight& studioEnvironment() {
    static const EnvironmentLight studio(makeStudioEnvironment(), 1.0f, 0.0f);
    return studio;
}

FrameLighting lightFrame(const Scene& scene, LightSelection selection, const Mat4d& worldToEye,
                         bool metallicRoughnessDrawn) {
    FrameLighting lighting;
    ShadingContext& pbr = lighting.metallicRoughness;
    pbr.eyeToWorld = Mat3f(scene.camera.cameraToWorld.upperLeft3x3());
    pbr.orthographic = scene.camera.kind == ProjectionKind::Orthographic;
    if (selection == LightSelection::None) return lighting;
    const bool sceneHasLight = !scene.lights.empty() || scene.environment;
    if (selection == LightSelection::File && sceneHasLight) {
        lighting.lambertLights = lightsInEyeSpace(scene.lights, worldToEye);
        pbr.lights = lighting.lambertLights;
        pbr.environment = scene.environment.get();
        return lighting;
    }
    // The default lighting (docs/shading.md): Lambert keeps its historic camera-fixed rig;
    // the metallic-roughness shader gets the studio environment (or the --environment).
    lighting.lambertLights = lightsInEyeSpace(defaultLights(scene.camera), worldToEye);
    if (scene.environment) pbr.environment = scene.environment.get();
    else if (metallicRoughnessDrawn) pbr.environment = &studioEnvironment();  // prefiltered only when needed
    return lighting;
}

void drawEnvironmentBackground(const EnvironmentLight& environment, const Camera& camera, const Mat4d& worldToEye,
                               const Mat4d& eyeToClip, Framebuffer& framebuffer) {
    const Mat4d clipToEye = eyeToClip.inverse();
    const Mat3d eyeToWorld = worldToEye.rigidInverse().upperLeft3x3();
    const bool orthographic = camera.kind == ProjectionKind::Orthographic;
    const int width = framebuffer.width(), height = framebuffer.height();
    parallelForRange(static_cast<std::size_t>(height), 8, [&](std::size_t begin, std::size_t end) {
        for (std::size_t row = begin; row < end; ++row) {
            const int y = static_cast<int>(row);
            for (int x = 0; x < width; ++x) {
                double ndcX = (x + 0.5) / width * 2 - 1, ndcY = 1 - (y + 0.5) / height * 2;
                Vec4d p = clipToEye * Vec4d{ndcX, ndcY, 0, 1};
                Vec3d eyeDirection = orthographic ? Vec3d{0, 0, -1} : p.xyz() / p.w;
                Vec3f d = Vec3f(normalize(eyeToWorld * eyeDirection));
                Vec4f c{environment.radiance(d), 1.0f};
                Vec4f* samples = framebuffer.colorSamples(x, y);
                for (int s = 0; s < framebuffer.samplesPerPixel(); ++s) samples[s] = c;
            }
        }
    });
}

}  // namespace rasterpipe
