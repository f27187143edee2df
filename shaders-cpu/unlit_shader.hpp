// The unlit shader (KHR_materials_unlit; "shading": "unlit" in a JSON scene): the base
// colour exactly, no lighting, no emission. With --samples 1 this makes rasterpipe's output
// comparable pixel for pixel with any conformant GL rasterizer.
#pragma once

#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

class UnlitShader final : public FragmentShader {
public:
    explicit UnlitShader(const Material& material) : material_(material) {}
    VaryingMask varyingsRead() const override;
    bool mayDiscard() const override { return material_.alphaMode == AlphaMode::Mask; }
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;

private:
    const Material& material_;
};

}  // namespace rasterpipe
