// The contract between the rasterizer and the CPU shader programs in shaders-cpu/.
//
// A fragment shader receives the perspective-correct varyings at the pixel centre (shading
// runs once per pixel and triangle, like MSAA on a GPU; coverage and depth are per sample)
// and returns a linear-light, straight-alpha colour, or discards the fragment.
#pragma once

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/pipeline/varyings.hpp>
#include <rasterpipe/scene/texture.hpp>

namespace rasterpipe {

struct FragmentInput {
    int x = 0, y = 0;   // the pixel
    Varyings varyings;  // at the pixel centre, perspective-correct
    // Screen-space derivatives of TEXCOORD_0 and TEXCOORD_1 per pixel step (right, and down
    // the image), for mipmapping, found by `textureLod` (per pixel or per 2×2 quad); the
    // sampler picks λ by the same rule.
    Vec2f texcoordDx, texcoordDy, texcoord1Dx, texcoord1Dy;
    TextureLodRule textureLod = kDefaultTextureLodRule;
    bool frontFacing = true;
    Vec3f faceNormal;   // eye space, out of the front face
};

struct FragmentOutput {
    Vec4f color;  // linear light, straight alpha
    bool discard = false;
};

class FragmentShader {
public:
    virtual ~FragmentShader() = default;
    virtual FragmentOutput shade(const FragmentInput& input) const = 0;
};

}  // namespace rasterpipe
