// The base colour every material shader starts from (glTF 2.0 §3.9.2): base colour factor ×
// base colour texture (sRGB-decoded on load) × COLOR_0, all in linear light; and the alpha
// mode's discard (§3.9.4: MASK keeps a fragment when alpha ≥ alphaCutoff).
#pragma once

#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/raster/fragment_batch.hpp>
#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

// The texture coordinates of `binding`'s TEXCOORD set at this fragment, with derivatives.
void bindingTexcoords(const TextureBinding& binding, const FragmentInput& input, Vec2f& uv, Vec2f& duvdx,
                      Vec2f& duvdy);

Vec4f materialBaseColor(const Material& material, const FragmentInput& input);

// The base colour of every lane of `batch` into out.color (live lanes at least); a material
// without a base colour texture takes a loop over the lanes that vectorizes.
void materialBaseColors(const Material& material, const FragmentBatch& batch, FragmentBatchOutput& out);

// The varying slots materialBaseColor and materialEmission read for `material`.
VaryingMask materialVaryingsRead(const Material& material);

Vec3f materialEmission(const Material& material, const FragmentInput& input);

// True when the alpha mode removes this fragment.
bool alphaModeDiscards(const Material& material, float alpha);

// Alpha as written: 1 for OPAQUE (§3.9.4: "the alpha value is ignored").
float alphaModeOutput(const Material& material, float alpha);

// The loop of the lit shaders: the base colour of every lane (materialBaseColors), the
// alpha mode's discard, and out.color = shadeLane(lane, base) for each live lane that stays.
template <class ShadeLane>
void shadeLitLanes(const Material& material, const FragmentBatch& batch, FragmentBatchOutput& out,
                   ShadeLane&& shadeLane) {
    materialBaseColors(material, batch, out);
    for (int lane = 0; lane < batch.laneCount(); ++lane) {
        if (!batch.isLive(lane)) continue;
        Vec4f base = out.colorOf(lane);
        if (alphaModeDiscards(material, base.w)) {
            out.discardMask |= 1u << lane;
            continue;
        }
        out.setColor(lane, shadeLane(lane, base));
    }
}

}  // namespace rasterpipe
