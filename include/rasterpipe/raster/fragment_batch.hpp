// A batch of fragments for the fragment shader: up to kMaxBatchQuads 2×2 quads of one
// triangle, their varyings stored slot by slot (structure of arrays), so that a shader's loop
// over the lanes vectorizes and screen-space derivatives come from the quad, as on a GPU.
//
// Lanes: quad q holds lanes 4q … 4q + 3 in OpenGL's quad order. Quads are aligned to GL's
// window origin, the bottom-left corner of the image (the texture LOD rules of texture.hpp
// depend on it): lane 0 is the quad's lower-left pixel in GL terms, at an even GL column and
// row; lane 1 is to its right, lane 2 above it (the image row above: y − 1, rows run down),
// lane 3 diagonal. GL row g is image row height − 1 − g.
//
// Implements: the batch and output types, lane positions, one lane seen as a FragmentInput.
// Does not implement: filling a batch (fragment_quad.hpp does that, for every back end).
#pragma once

#include <array>
#include <cstdint>

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/pipeline/varyings.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe {

struct ScreenTriangle;  // pipeline/primitive_assembly.hpp

inline constexpr int kQuadLanes = 4;
inline constexpr int kMaxBatchQuads = 4;
inline constexpr int kMaxBatchLanes = kQuadLanes * kMaxBatchQuads;  // 16 floats: one AVX-512 register

// The texture-coordinate derivatives a batch carries per lane: ∂u/∂x, ∂v/∂x, ∂u/∂y, ∂v/∂y of
// TEXCOORD_0 and then of TEXCOORD_1, per pixel step right and down the image.
enum TexcoordDerivative : int {
    kTexcoord0DuDx = 0,
    kTexcoord0DvDx,
    kTexcoord0DuDy,
    kTexcoord0DvDy,
    kTexcoord1DuDx,
    kTexcoord1DvDx,
    kTexcoord1DuDy,
    kTexcoord1DvDy,
    kTexcoordDerivativeCount,
};

// One fragment on its own: what the shader of one lane sees (FragmentBatch::laneInput).
struct FragmentInput {
    int x = 0, y = 0;   // the pixel
    Varyings varyings;  // at the pixel centre, perspective-correct
    // Screen-space derivatives of TEXCOORD_0 and TEXCOORD_1 per pixel step (right, and down
    // the image), for mipmapping, found by `textureLod` (per pixel or per 2×2 quad); the
    // sampler picks λ by the same rule.
    Vec2f texcoordDx, texcoordDy, texcoord1Dx, texcoord1Dy;
    TextureLodRule textureLod = kDefaultTextureLodRule;
    bool frontFacing = true;
    Vec3f faceNormal;  // eye space, out of the front face
};

struct FragmentOutput {
    Vec4f color;  // linear light, straight alpha
    bool discard = false;
};

struct FragmentBatch {
    int quadCount = 0;
    std::array<int, kMaxBatchQuads> quadX{}, quadY{};  // image pixel of each quad's lane 0
    std::uint32_t liveMask = 0;        // bit l: lane l is covered and passed the depth test
    VaryingMask varyingMask = 0;       // the slots that were interpolated
    TextureLodRule textureLod = kDefaultTextureLodRule;
    bool frontFacing = true;
    Vec3f faceNormal;                  // eye space, out of the front face
    // The triangle the batch's fragments belong to (its screen vertices with their varyings,
    // planesCut, primitiveIndex), for shaders that need more of it than frontFacing and
    // faceNormal: the wireframe's barycentrics, Gouraud's vertex lighting, the clipped view.
    // Null for lines and points (setSingleFragment). Valid only during the shade call.
    const ScreenTriangle* triangle = nullptr;
    alignas(64) float varyings[kVaryingCount][kMaxBatchLanes];
    alignas(64) float texcoordDerivatives[kTexcoordDerivativeCount][kMaxBatchLanes];

    int laneCount() const { return quadCount * kQuadLanes; }
    int laneX(int lane) const { return quadX[static_cast<std::size_t>(lane / kQuadLanes)] + (lane & 1); }
    int laneY(int lane) const { return quadY[static_cast<std::size_t>(lane / kQuadLanes)] - ((lane >> 1) & 1); }
    bool isLive(int lane) const { return (liveMask >> lane) & 1u; }

    // Lane `lane` as a FragmentInput (slots outside varyingMask read as 0).
    FragmentInput laneInput(int lane) const;
};

struct FragmentBatchOutput {
    alignas(64) float color[4][kMaxBatchLanes];  // RGBA, linear light, straight alpha
    std::uint32_t discardMask = 0;               // bit l: lane l was discarded

    void setColor(int lane, Vec4f c) {
        color[0][lane] = c.x;
        color[1][lane] = c.y;
        color[2][lane] = c.z;
        color[3][lane] = c.w;
    }
    Vec4f colorOf(int lane) const { return {color[0][lane], color[1][lane], color[2][lane], color[3][lane]}; }
    FragmentOutput laneOutput(int lane) const { return {colorOf(lane), ((discardMask >> lane) & 1u) != 0}; }
};

}  // namespace rasterpipe
