#include "base_color.hpp"

namespace rasterpipe {

namespace {

// The binding's texture coordinate and its derivatives through KHR_texture_transform.
void transformedTexcoords(const TextureBinding& binding, Vec2f& uv, Vec2f& duvdx, Vec2f& duvdy) {
    uv = applyTextureTransform(binding.transform, uv, true);
    duvdx = applyTextureTransform(binding.transform, duvdx, false);
    duvdy = applyTextureTransform(binding.transform, duvdy, false);
}

// factor × COLOR_0 × texture: materialBaseColor for one fragment and for a batch's lanes.
Vec4f baseColorOf(const Material& material, Vec4f vertex, Vec2f uv, Vec2f dx, Vec2f dy, TextureLodRule lod) {
    Vec4f c = material.baseColorFactor;
    c = Vec4f{c.x * vertex.x, c.y * vertex.y, c.z * vertex.z, c.w * vertex.w};
    if (material.baseColorTexture) {
        transformedTexcoords(material.baseColorTexture, uv, dx, dy);
        Vec4f t = sampleTexture(material.baseColorTexture, uv, dx, dy, lod);
        c = Vec4f{c.x * t.x, c.y * t.y, c.z * t.z, c.w * t.w};
    }
    return c;
}

}  // namespace

void bindingTexcoords(const TextureBinding& binding, const FragmentInput& input, Vec2f& uv, Vec2f& duvdx,
                      Vec2f& duvdy) {
    bool second = binding.texcoordSet == 1;
    uv = second ? input.varyings.texcoord1() : input.varyings.texcoord();
    duvdx = second ? input.texcoord1Dx : input.texcoordDx;
    duvdy = second ? input.texcoord1Dy : input.texcoordDy;
    transformedTexcoords(binding, uv, duvdx, duvdy);
}

Vec4f materialBaseColor(const Material& material, const FragmentInput& input) {
    const bool second = material.baseColorTexture.texcoordSet == 1;
    return baseColorOf(material, input.varyings.color(), second ? input.varyings.texcoord1() : input.varyings.texcoord(),
                       second ? input.texcoord1Dx : input.texcoordDx, second ? input.texcoord1Dy : input.texcoordDy,
                       input.textureLod);
}

void materialBaseColors(const Material& material, const FragmentBatch& batch, FragmentBatchOutput& out) {
    if (material.baseColorTexture) {
        // Straight from the batch's arrays, not through laneInput's copy of every slot.
        const bool second = material.baseColorTexture.texcoordSet == 1;
        const float* u = batch.varyings[second ? kVaryingTexcoord1U : kVaryingTexcoordU];
        const float* v = batch.varyings[second ? kVaryingTexcoord1V : kVaryingTexcoordV];
        const auto& d = batch.texcoordDerivatives;
        const float* dudx = d[second ? kTexcoord1DuDx : kTexcoord0DuDx];
        const float* dvdx = d[second ? kTexcoord1DvDx : kTexcoord0DvDx];
        const float* dudy = d[second ? kTexcoord1DuDy : kTexcoord0DuDy];
        const float* dvdy = d[second ? kTexcoord1DvDy : kTexcoord0DvDy];
        const float* red = batch.varyings[kVaryingColorR];
        const float* green = batch.varyings[kVaryingColorG];
        const float* blue = batch.varyings[kVaryingColorB];
        const float* alpha = batch.varyings[kVaryingColorA];
        for (int lane = 0; lane < batch.laneCount(); ++lane) {
            if (!batch.isLive(lane)) continue;
            const Vec4f vertex{red[lane], green[lane], blue[lane], alpha[lane]};
            out.setColor(lane, baseColorOf(material, vertex, {u[lane], v[lane]}, {dudx[lane], dvdx[lane]},
                                           {dudy[lane], dvdy[lane]}, batch.textureLod));
        }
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
