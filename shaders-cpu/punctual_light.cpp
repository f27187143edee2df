#include "punctual_light.hpp"

#include <algorithm>
#include <cmath>

namespace rasterpipe {

namespace {

// Below this squared distance (in scene units²) a point light sits on the surface; its 1/d²
// is capped there instead of dividing by zero.
constexpr float kMinimumDistanceSquared = 1e-8f;

}  // namespace

void setSpotCone(EyeSpaceLight& light, float innerConeAngle, float outerConeAngle) {
    // KHR_lights_punctual, "Inner and Outer Cone Angles" (implementation note).
    light.spotScale = 1.0f / std::max(0.001f, std::cos(innerConeAngle) - std::cos(outerConeAngle));
    light.spotOffset = -std::cos(outerConeAngle) * light.spotScale;
}

float rangeWindow(float distance, float range) {
    if (!std::isfinite(range)) return 1.0f;
    float ratio = distance / range;
    float ratio2 = ratio * ratio;
    return std::clamp(1.0f - ratio2 * ratio2, 0.0f, 1.0f);
}

float spotConeAttenuation(float cd, float scale, float offset) {
    float a = std::clamp(cd * scale + offset, 0.0f, 1.0f);
    return a * a;
}

LightIncidence lightIncidenceAt(const EyeSpaceLight& light, Vec3f eyePosition) {
    if (light.kind == EyeSpaceLight::Kind::Directional) return {light.towardsLight, light.intensity};
    Vec3f toLight = light.position - eyePosition;
    float distanceSquared = std::max(lengthSquared(toLight), kMinimumDistanceSquared);
    float distance = std::sqrt(distanceSquared);
    Vec3f l = toLight / distance;
    // Candela → lux at normal incidence: I / d², windowed by the range.
    float attenuation = rangeWindow(distance, light.range) / distanceSquared;
    if (light.kind == EyeSpaceLight::Kind::Spot) attenuation *= spotConeAttenuation(dot(light.spotDirection, -l), light.spotScale, light.spotOffset);
    return {l, light.intensity * attenuation};
}

}  // namespace rasterpipe
