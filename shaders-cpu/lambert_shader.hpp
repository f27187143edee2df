// The lit shader: Lambert's diffuse reflection, colour = base · (ambient + Σ max(0, N·L) ·
// radiance) + emission, per fragment in eye space.
//
// Implements: directional, point (inverse-square falloff) and ambient lights; the
// interpolated vertex normal, renormalised, or the face normal when the mesh has none; the
// normal flipped on back faces of double-sided materials (glTF 2.0 §3.9.5).
// Does not implement: specular terms, shadows, metallic-roughness PBR.
#pragma once

#include <vector>

#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

struct EyeSpaceLight {
    enum class Kind { Directional, Point, Ambient };
    Kind kind = Kind::Directional;
    Vec3f towardsLight{0, 0, 1};  // unit, eye space (directional)
    Vec3f position;               // eye space (point)
    Vec3f radiance{1, 1, 1};      // colour × intensity, linear light
};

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
