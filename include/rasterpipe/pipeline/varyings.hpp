// Varyings: the per-vertex attributes that the rasterizer interpolates (perspective-correct)
// and hands to the fragment shader. A fixed-capacity array of floats, so that clipping and
// interpolation are one loop for every attribute and no stage allocates per vertex.
//
// Implements: the slot layout every stage and shader agrees on, and linear blending.
// Does not implement: a variable layout per draw (all slots are always carried; at
// kVaryingCount = 18 floats this costs less than it would to branch on a layout; a shader's
// varyingsRead() keeps the back ends from interpolating slots it does not read).
#pragma once

#include <array>
#include <cstdint>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

// The slot layout. Colour is linear-light RGBA; the normal, tangent and position are in eye
// space (camera-relative, hence precise even for a scene far from the world origin). The
// tangent is glTF's TANGENT (§3.7.2.1: xyz a unit vector, w = ±1 the handedness of the
// bitangent B = w · cross(N, T)); w = 0 at every vertex of a mesh without tangents, so an
// interpolated |w| < ½ says "no tangent" (the normal-mapping shaders then build a per-pixel
// frame, shaders-cpu/surface_normal.hpp).
enum VaryingSlot : int {
    kVaryingColorR = 0,
    kVaryingColorG,
    kVaryingColorB,
    kVaryingColorA,
    kVaryingTexcoordU,
    kVaryingTexcoordV,
    kVaryingNormalX,
    kVaryingNormalY,
    kVaryingNormalZ,
    kVaryingEyePositionX,
    kVaryingEyePositionY,
    kVaryingEyePositionZ,
    kVaryingTexcoord1U,
    kVaryingTexcoord1V,
    kVaryingTangentX,
    kVaryingTangentY,
    kVaryingTangentZ,
    kVaryingTangentW,
    kVaryingCount = 18,
};

// A set of slots, bit s for VaryingSlot s: what a fragment shader reads (fragment_shader.hpp).
using VaryingMask = std::uint32_t;
inline constexpr VaryingMask kAllVaryings = (VaryingMask{1} << kVaryingCount) - 1;
inline constexpr VaryingMask varyingBit(VaryingSlot slot) { return VaryingMask{1} << slot; }
inline constexpr VaryingMask kColorVaryings =
    varyingBit(kVaryingColorR) | varyingBit(kVaryingColorG) | varyingBit(kVaryingColorB) | varyingBit(kVaryingColorA);
inline constexpr VaryingMask kTexcoordVaryings = varyingBit(kVaryingTexcoordU) | varyingBit(kVaryingTexcoordV) |
                                                 varyingBit(kVaryingTexcoord1U) | varyingBit(kVaryingTexcoord1V);
inline constexpr VaryingMask kNormalVaryings =
    varyingBit(kVaryingNormalX) | varyingBit(kVaryingNormalY) | varyingBit(kVaryingNormalZ);
inline constexpr VaryingMask kEyePositionVaryings =
    varyingBit(kVaryingEyePositionX) | varyingBit(kVaryingEyePositionY) | varyingBit(kVaryingEyePositionZ);

inline constexpr VaryingMask kTangentVaryings = varyingBit(kVaryingTangentX) | varyingBit(kVaryingTangentY) |
                                                varyingBit(kVaryingTangentZ) | varyingBit(kVaryingTangentW);

struct Varyings {
    std::array<float, kVaryingCount> values{};

    Vec4f color() const { return {values[kVaryingColorR], values[kVaryingColorG], values[kVaryingColorB], values[kVaryingColorA]}; }
    Vec2f texcoord() const { return {values[kVaryingTexcoordU], values[kVaryingTexcoordV]}; }
    Vec2f texcoord1() const { return {values[kVaryingTexcoord1U], values[kVaryingTexcoord1V]}; }
    Vec3f normal() const { return {values[kVaryingNormalX], values[kVaryingNormalY], values[kVaryingNormalZ]}; }
    Vec4f tangent() const {
        return {values[kVaryingTangentX], values[kVaryingTangentY], values[kVaryingTangentZ], values[kVaryingTangentW]};
    }
    Vec3f eyePosition() const {
        return {values[kVaryingEyePositionX], values[kVaryingEyePositionY], values[kVaryingEyePositionZ]};
    }
    void setColor(Vec4f c) {
        values[kVaryingColorR] = c.x;
        values[kVaryingColorG] = c.y;
        values[kVaryingColorB] = c.z;
        values[kVaryingColorA] = c.w;
    }
    void setTexcoord(Vec2f t) {
        values[kVaryingTexcoordU] = t.x;
        values[kVaryingTexcoordV] = t.y;
    }
    void setTexcoord1(Vec2f t) {
        values[kVaryingTexcoord1U] = t.x;
        values[kVaryingTexcoord1V] = t.y;
    }
    void setNormal(Vec3f n) {
        values[kVaryingNormalX] = n.x;
        values[kVaryingNormalY] = n.y;
        values[kVaryingNormalZ] = n.z;
    }
    void setTangent(Vec4f t) {
        values[kVaryingTangentX] = t.x;
        values[kVaryingTangentY] = t.y;
        values[kVaryingTangentZ] = t.z;
        values[kVaryingTangentW] = t.w;
    }
    void setEyePosition(Vec3f p) {
        values[kVaryingEyePositionX] = p.x;
        values[kVaryingEyePositionY] = p.y;
        values[kVaryingEyePositionZ] = p.z;
    }
};

// a + (b − a)·t, slot by slot. Used at clip-plane crossings (t in clip space, where
// attributes are still linear in the homogeneous coordinates).
inline Varyings lerpVaryings(const Varyings& a, const Varyings& b, double t) {
    Varyings r;
    for (int i = 0; i < kVaryingCount; ++i)
        r.values[i] = static_cast<float>(a.values[i] + (static_cast<double>(b.values[i]) - a.values[i]) * t);
    return r;
}

}  // namespace rasterpipe
