// Tone mapping: the stage between the resolved linear image and its sRGB encoding
// (Framebuffer::resolve → toneMapImage → encodeToSrgb8), which maps scene-referred linear
// light to display-referred linear light in [0, 1].
//
// Implements, after scaling by 2^exposure (--exposure EV):
// - None: the identity; the encoder clamps to [0, 1]. The default (docs/shading.md, "Tone
//   mapping"): the output is then exactly the shading result, comparable with the
//   specification's formulas, and unlit materials keep their exact base colour.
// - PbrNeutral: Khronos PBR Neutral (Khronos 3D Commerce, "PBR Neutral Tone Mapping", 2024):
//   a toe offset below 0.08, identity up to 0.76, a shoulder compressing the peak channel
//   to 1 with a desaturation of 0.15 towards white.
// - Aces: ACES filmic by Stephen Hill's fit (BakingLab ACES.hlsl: sRGB → ACES AP1-ish input
//   matrix, the RRT+ODT rational fit, output matrix, clamp), as the glTF Sample Viewer uses
//   it, without its exposure boost (÷ 0.6).
// - Agx: Troy Sobotka's AgX in Benjamin Wrensch's minimal formulation ("Minimal AgX
//   Implementation", iolite engine, 2024): inset matrix, log2 over [−12.47393, 4.026069] EV,
//   the 6th-order polynomial fit of the default contrast curve, outset matrix, "base" look
//   (no punchy or golden grade); its display-encoded result is linearised by x^2.2 (as
//   three.js and the Sample Viewer do) so that the sRGB encoder can follow.
// Alpha is left alone. Does not implement: a display other than sRGB, auto exposure.
#pragma once

#include <cstddef>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

enum class ToneMapper { None, PbrNeutral, Aces, Agx };

// "none", "pbr-neutral", "aces", "agx": the names on the command line.
const char* toneMapperName(ToneMapper mapper);

// One colour through `mapper` (no exposure).
Vec3f toneMap(Vec3f linear, ToneMapper mapper);

// `count` colours scaled by 2^exposureEv and tone mapped, in place (alpha kept).
void toneMapColors(Vec4f* colors, std::size_t count, ToneMapper mapper, double exposureEv);

// Every pixel of `image` scaled by 2^exposureEv and tone mapped, in place (rows in parallel).
void toneMapImage(LinearImage& image, ToneMapper mapper, double exposureEv);

}  // namespace rasterpipe
