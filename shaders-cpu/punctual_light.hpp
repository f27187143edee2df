// Punctual lights in eye space, as KHR_lights_punctual defines them, and the light each one
// brings to a point: what the lit shaders (Lambert, metallic-roughness) sum over.
//
// Implements: directional lights (intensity in lux, travelling along the node's −Z), point
// and spot lights (intensity in candela, inverse-square falloff), the extension's recommended
// range window max(min(1 − (d/range)⁴, 1), 0) / d², the spot cone's smooth attenuation
// between innerConeAngle and outerConeAngle (the extension's lightAngleScale/Offset, squared),
// and the ambient light of JSON scenes (a constant illuminance, for the Lambert shader only).
// Does not implement: area lights, shadows.
#pragma once

#include <limits>
#include <vector>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

struct EyeSpaceLight {
    enum class Kind { Directional, Point, Spot, Ambient };
    Kind kind = Kind::Directional;
    Vec3f towardsLight{0, 0, 1};  // unit, eye space (directional): −(direction of travel)
    Vec3f position;               // eye space (point, spot)
    Vec3f spotDirection{0, 0, -1};  // unit, eye space (spot): the direction the cone points
    // colour × intensity, linear light: lux (directional), candela (point, spot).
    Vec3f intensity{1, 1, 1};
    float range = std::numeric_limits<float>::infinity();  // point, spot; infinite when absent
    // Spot cone, precomputed as KHR_lights_punctual's implementation note does:
    // scale = 1 / max(0.001, cos(inner) − cos(outer)), offset = −cos(outer) · scale.
    float spotScale = 1, spotOffset = 0;
};

// Sets the spot cone of `light` from its inner and outer cone angles (radians).
void setSpotCone(EyeSpaceLight& light, float innerConeAngle, float outerConeAngle);

// The light that reaches a point: the unit direction towards the light, and the illuminance
// it brings to a surface facing it (lux; multiply by max(0, N·L) for the surface's own).
struct LightIncidence {
    Vec3f towardsLight;
    Vec3f illuminance;
};

// KHR_lights_punctual's recommended range window: max(min(1 − (d/range)⁴, 1), 0), 1 for an
// infinite range (the 1/d² is applied separately).
float rangeWindow(float distance, float range);

// The spot cone's angular attenuation for cd = cos(angle between the cone's axis and the
// direction from the light to the point): saturate(cd · scale + offset)².
float spotConeAttenuation(float cd, float scale, float offset);

// The incidence of a directional, point or spot light at `eyePosition`. Not for ambient lights.
LightIncidence lightIncidenceAt(const EyeSpaceLight& light, Vec3f eyePosition);

}  // namespace rasterpipe
