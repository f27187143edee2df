// The lit shader: Lambert's diffuse reflection, colour = base · (ambient + Σ max(0, N·L) ·
// radiance) + emission, per fragment in eye space.
//
// Implements: directional, point and spot lights (punctual_light.hpp: inverse-square falloff,
// range window, cone) and ambient lights, each light's intensity taken as the illuminance E
// it brings (so without 1/π: the historic convention of this shader); the
// interpolated vertex normal, renormalised, or the face normal when the mesh has none; the
// normal flipped on back faces of double-sided materials (glTF 2.0 §3.9.5).
// Does not implement: specular terms, shadows, image-based lighting, normal maps (the
// metallic-roughness shader, pbr_shader.hpp, does all of these).
#pragma once

#include <vector>

#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/scene/material.hpp>

#include "punctual_light.hpp"

namespace rasterpipe {

class LambertShader final : public FragmentShader {
public:
    LambertShader(const Material& material, const std::vector<EyeSpaceLight>& lights)
        : material_(material), lights_(lights) {}
    VaryingMask varyingsRead() const override;
    bool mayDiscard() const override { return material_.alphaMode == AlphaMode::Mask; }
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;

private:
    Vec4f shadeLane(const FragmentInput& input, Vec4f base) const;

    const Material& material_;
    const std::vector<EyeSpaceLight>& lights_;
};

}  // namespace rasterpipe
