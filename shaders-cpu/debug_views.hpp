// The debug views of --shader (pipeline/shader_choice.hpp, docs/shading.md "Debug views"):
// shaders that draw one quantity of the pipeline instead of the lit colour, and the two
// whole-frame steps that finish a view after the last draw (overdraw, depth).
//
// Every view honours its material's alpha mask (a MASK fragment below the cutoff is
// discarded, so cut-outs keep their shape) and writes alpha 1. The views that write a
// quantity as colour (normals, uv) write the linear value whose sRGB encoding is that
// quantity, so the 8-bit PNG holds n · ½ + ½ or fract(u) itself (with --tone-mapping none).
//
// Implements: the views below, one file each (shaders-cpu/*_view.cpp).
// Does not implement: their draw states (render.cpp: the overdraw view blends by Add with
// hidden-surface removal off; views draw blended materials opaquely).
#pragma once

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/raster/fragment_shader.hpp>
#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

// The linear value that the sRGB encoder turns into `display` (each in [0, 1]).
Vec3f linearForDisplay(Vec3f display);

// What the views of one quantity share: their material (for its alpha mask and inputs).
class MaterialView : public FragmentShader {
public:
    explicit MaterialView(const Material& material) : material_(material) {}
    bool mayDiscard() const override { return material_.alphaMode == AlphaMode::Mask; }

protected:
    const Material& material_;
};

// What the views drawn over the material's own shading share (wireframe, clipped): that
// shader, whose varyings they read and whose discards they keep.
class OverlayView : public FragmentShader {
public:
    explicit OverlayView(const FragmentShader& shaded) : shaded_(shaded) {}
    VaryingMask varyingsRead() const override { return shaded_.varyingsRead(); }
    bool mayDiscard() const override { return shaded_.mayDiscard(); }

protected:
    const FragmentShader& shaded_;
};

// The shading normal of surface_normal.hpp (normal map included, flipped on back faces), in
// eye space: colour n · ½ + ½ (+X right red, +Y up green, +Z towards the viewer blue), or,
// `raw`, n itself (the normal AOV of an OpenEXR output).
class NormalsView final : public MaterialView {
public:
    NormalsView(const Material& material, bool raw) : MaterialView(material), raw_(raw) {}
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;

private:
    bool raw_;
};

// The eye-space distance along −Z, d = −z_eye, in every colour channel: finished by
// finishDepthView (a grey ramp over the frame's range) or written as is (the depth AOV).
class DepthView final : public MaterialView {
public:
    using MaterialView::MaterialView;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

// Every sample a fragment wrote (depth < 1) becomes a grey of its distance d over the range
// [dmin, dmax] of those samples: display value 1 at dmin (white) to 0.1 at dmax, so the
// farthest surface stays apart from a black background. Other samples keep their colour.
void finishDepthView(Framebuffer& framebuffer);

// TEXCOORD_0 as colour: (fract u, fract v, 0), so a repeating texture's tiles show.
class UvView final : public MaterialView {
public:
    using MaterialView::MaterialView;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

// The shading of `shaded` (the material's own shader) with the edges of the drawn triangle
// over it: the screen-space barycentrics λ of each lane, their derivatives from the lane's
// 2×2 quad (coarse differences, as dFdx/dFdy), and per edge the distance in pixels
// dᵢ = λᵢ / (|∂λᵢ/∂x| + |∂λᵢ/∂y|); a line of kWireframeWidth pixels, its edge smoothed over
// one pixel, black (white over dark shading). The drawn triangles are the clipper's fan pieces, so the edges clipping made
// show. Lines and points are drawn without an overlay.
class WireframeView final : public OverlayView {
public:
    static constexpr float kWireframeWidth = 1.25f;  // pixels
    using OverlayView::OverlayView;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

// One count per fragment, in red (drawn with BlendMode::Add onto a framebuffer cleared to 0),
// finished by finishOverdrawView into a heat map. What it counts: the fragments that pass the
// depth test when drawn in submission order, with hidden-surface removal off (the Add blend
// alone keeps the tiled back end from holding draws back, raster_backend.hpp), on every back
// end: the fragments a renderer without hidden-surface removal shades. A discarded fragment
// (alpha mask) is not counted.
class OverdrawView final : public MaterialView {
public:
    using MaterialView::MaterialView;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

// The colour of each count (the red channel) of the overdraw view: `background` where it is
// 0, then dark blue (1), cyan (2), green (3), yellow (4), orange (5), red (6), magenta (7),
// white (8 and more).
void finishOverdrawView(Framebuffer& framebuffer, Vec4f background);
Vec3f overdrawHeatColor(int count);

// Triangles the frustum clipper cut (ScreenTriangle::planesCut ≠ 0) in kClippedHighlight,
// lit by a head light (½ + ½ |N_face · V|) so their shape shows; the others shaded by
// `shaded`, the material's own shader.
class ClippedView final : public OverlayView {
public:
    static constexpr Vec3f kClippedHighlight{1.0f, 0.05f, 0.6f};  // linear: a saturated magenta
    using OverlayView::OverlayView;
    VaryingMask varyingsRead() const override { return shaded_.varyingsRead() | kEyePositionVaryings; }
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

// The level of detail λ at which the base colour texture is sampled (texture.hpp, by the
// batch's LOD rule), clamped to the texture's levels, as a colour: level 0 red, 1 yellow,
// 2 green, 3 cyan, 4 blue, 5 magenta, then repeating; a fractional λ blends the colours of
// the two levels around it (the two a trilinear filter reads). A material without a base
// colour texture is grey.
class MipLevelView final : public MaterialView {
public:
    using MaterialView::MaterialView;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};
Vec3f mipLevelColor(int level);

// Front faces kFrontColor, back faces kBackColor (visible only on double-sided materials:
// the others are culled), each lit by a head light (½ + ½ |N_face · V|) so shape shows.
class FacingView final : public MaterialView {
public:
    static constexpr Vec3f kFrontColor{0.1f, 0.3f, 1.0f};  // linear: blue
    static constexpr Vec3f kBackColor{1.0f, 0.1f, 0.05f};  // linear: red
    using MaterialView::MaterialView;
    VaryingMask varyingsRead() const override;
    void shade(const FragmentBatch& batch, FragmentBatchOutput& out) const override;
};

// ½ + ½ |N_face · V| at an eye-space position: the head light of the clipped and facing views.
float headLight(Vec3f faceNormal, Vec3f eyePosition);

}  // namespace rasterpipe
