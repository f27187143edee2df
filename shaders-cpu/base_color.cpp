#include "base_color.hpp"

namespace rasterpipe {

void bindingTexcoords(const TextureBinding& binding, const FragmentInput& input, Vec2f& uv, Vec2f& duvdx,
                      Vec2f& duvdy) {
    bool second = binding.texcoordSet == 1;
    uv = second ? input.varyings.texcoord1() : input.varyings.texcoord();
    duvdx = second ? input.texcoord1Dx : input.texcoordDx;
    duvdy = second ? input.texcoord1Dy : input.texcoordDy;
    uv = applyTextureTransform(binding.transform, uv, true);
    duvdx = applyTextureTransform(binding.transform, duvdx, false);
    duvdy = applyTextureTransform(binding.transform, duvdy, false);
}

Vec4f materialBaseColor(const Material& material, const FragmentInput& input) {
    Vec4f c = material.baseColorFactor;
    Vec4f vertex = input.varyings.color();
    c = Vec4f{c.x * vertex.x, c.y * vertex.y, c.z * vertex.z, c.w * vertex.w};
    if (material.baseColorTexture) {
        Vec2f uv, dx, dy;
        bindingTexcoords(material.baseColorTexture, input, uv, dx, dy);
        Vec4f t = sampleTexture(material.baseColorTexture, uv, dx, dy, input.textureLod);
        c = Vec4f{c.x * t.x, c.y * t.y, c.z * t.z, c.w * t.w};
    }
    return c;
}

void materialBaseColors(const Material& material, const FragmentBatch& batch, FragmentBatchOutput& out) {
    if (material.baseColorTexture) {
        for (int lane = 0; lane < batch.laneCount(); ++lane)
            if (batch.isLive(lane)) out.setColor(lane, materialBaseColor(material, batch.laneInput(lane)));
        return;
    }
    const Vec4f factor = material.baseColorFactor;
    const int lanes = batch.laneCount();
    for (int c = 0; c < 4; ++c) {
        const float* vertex = batch.varyings[kVaryingColorR + c];
        for (int lane = 0; lane < lanes; ++lane) out.color[c][lane] = factor[c] * vertex[lane];
    }
}

VaryingMask materialVaryingsRead(const Material& material) {
    VaryingMask mask = kColorVaryings;
    if (material.baseColorTexture || material.emissiveTexture) mask |= kTexcoordVaryings;
    return mask;
}

Vec3f materialEmission(const Material& material, const FragmentInput& input) {
    Vec3f e = material.emissiveFactor;
    if (material.emissiveTexture) {
        Vec2f uv, dx, dy;
        bindingTexcoords(material.emissiveTexture, input, uv, dx, dy);
        Vec4f t = sampleTexture(material.emissiveTexture, uv, dx, dy, input.textureLod);
        e = Vec3f{e.x * t.x, e.y * t.y, e.z * t.z};
    }
    return e;
}

bool alphaModeDiscards(const Material& material, float alpha) {
    return material.alphaMode == AlphaMode::Mask && alpha < material.alphaCutoff;
}

float alphaModeOutput(const Material& material, float alpha) {
    return material.alphaMode == AlphaMode::Blend ? alpha : 1.0f;
}

}  // namespace rasterpipe
