#include "surface_normal.hpp"

#include <cmath>

#include "base_color.hpp"

namespace rasterpipe {

namespace {

Vec3f laneVec3(const FragmentBatch& batch, int slot, int lane) {
    return {batch.varyings[slot][lane], batch.varyings[slot + 1][lane], batch.varyings[slot + 2][lane]};
}

Vec2f laneTexcoords(const FragmentBatch& batch, int texcoordSet, int lane) {
    int u = texcoordSet == 1 ? kVaryingTexcoord1U : kVaryingTexcoordU;
    return {batch.varyings[u][lane], batch.varyings[u + 1][lane]};
}

// Any unit vector perpendicular to unit n.
Vec3f perpendicularTo(Vec3f n) {
    Vec3f a = std::abs(n.x) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0};
    return normalize(cross(n, a));
}

// The per-pixel tangent frame of `lane` from its quad (header comment). Returns T and the
// handedness w (B = w · cross(N, T)).
Vec3f perPixelTangent(const Material& material, const FragmentBatch& batch, int lane, Vec3f n, float& w) {
    const int first = lane & ~(kQuadLanes - 1);
    const TextureBinding& binding = material.normalTexture;
    Vec3f p0 = laneVec3(batch, kVaryingEyePositionX, first);
    Vec3f dpdx = laneVec3(batch, kVaryingEyePositionX, first + 1) - p0;
    Vec3f dpdy = p0 - laneVec3(batch, kVaryingEyePositionX, first + 2);  // per row down the image
    Vec2f t0 = laneTexcoords(batch, binding.texcoordSet, first);
    Vec2f dtdx = applyTextureTransform(binding.transform, laneTexcoords(batch, binding.texcoordSet, first + 1) - t0, false);
    Vec2f dtdy = applyTextureTransform(binding.transform, t0 - laneTexcoords(batch, binding.texcoordSet, first + 2), false);
    // [∂P/∂u ∂P/∂v] = [∂P/∂x ∂P/∂y] · J⁻¹, J = [[∂u/∂x ∂u/∂y], [∂v/∂x ∂v/∂y]].
    float a = dtdx.x, b = dtdy.x, c = dtdx.y, d = dtdy.y;
    float det = a * d - b * c;
    w = 1;
    if (!(std::abs(det) > 0)) return perpendicularTo(n);
    Vec3f pu = (dpdx * d - dpdy * c) / det;
    Vec3f pv = (dpdy * a - dpdx * b) / det;
    Vec3f t = pu - n * dot(n, pu);
    if (!(lengthSquared(t) > 0)) return perpendicularTo(n);
    t = normalize(t);
    w = dot(cross(n, t), -pv) < 0 ? -1.0f : 1.0f;
    return t;
}

}  // namespace

Vec3f tangentSpaceNormal(Vec3f texel, float scale) {
    Vec3f n = texel * 2.0f - Vec3f{1, 1, 1};
    n = {n.x * scale, n.y * scale, n.z};
    float l = length(n);
    return l > 0 ? n / l : Vec3f{0, 0, 1};
}

VaryingMask surfaceNormalVaryingsRead(const Material& material) {
    VaryingMask mask = kNormalVaryings;
    if (material.normalTexture) mask |= kTexcoordVaryings | kTangentVaryings | kEyePositionVaryings;
    return mask;
}

void shadingNormals(const Material& material, const FragmentBatch& batch, Vec3f normals[kMaxBatchLanes]) {
    const float facing = batch.frontFacing ? 1.0f : -1.0f;
    for (int lane = 0; lane < batch.laneCount(); ++lane) {
        Vec3f n = laneVec3(batch, kVaryingNormalX, lane);
        n = lengthSquared(n) > 1e-12f ? normalize(n) : batch.faceNormal;
        if (!material.normalTexture) {
            normals[lane] = n * facing;
            continue;
        }
        Vec3f t;
        float w;
        Vec4f tangent{batch.varyings[kVaryingTangentX][lane], batch.varyings[kVaryingTangentY][lane],
                      batch.varyings[kVaryingTangentZ][lane], batch.varyings[kVaryingTangentW][lane]};
        Vec3f orthogonal = tangent.xyz() - n * dot(n, tangent.xyz());
        if (std::abs(tangent.w) >= 0.5f && lengthSquared(orthogonal) > 1e-12f) {
            t = normalize(orthogonal);
            w = tangent.w < 0 ? -1.0f : 1.0f;
        } else {
            t = perPixelTangent(material, batch, lane, n, w);
        }
        Vec3f b = cross(n, t) * w;
        FragmentInput input = batch.laneInput(lane);
        Vec2f uv, dx, dy;
        bindingTexcoords(material.normalTexture, input, uv, dx, dy);
        Vec3f texel = sampleTexture(material.normalTexture, uv, dx, dy, input.textureLod).xyz();
        Vec3f m = tangentSpaceNormal(texel, material.normalScale);
        Vec3f perturbed = t * m.x + b * m.y + n * m.z;
        float l = length(perturbed);
        normals[lane] = (l > 0 ? perturbed / l : n) * facing;
    }
}

}  // namespace rasterpipe
