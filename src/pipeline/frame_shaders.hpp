// The shaders of one frame (renderScene): one per mesh instance, made for its material by its
// shading model, by --shader's model or by a debug view (shader_choice.hpp), kept alive
// until the frame ends (a back end may hold draws back until then, raster_backend.hpp); and
// what a debug view changes in a frame: its draw state, the clear colour, the finishing step.
//
// Implements: the above. Does not implement: the shaders (shaders-cpu/).
#pragma once

#include <deque>
#include <optional>

#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/pipeline/shader_choice.hpp>
#include <rasterpipe/raster/raster_backend.hpp>

#include "frame_lighting.hpp"
#include "shaders-cpu/classic_shaders.hpp"
#include "shaders-cpu/debug_views.hpp"
#include "shaders-cpu/lambert_shader.hpp"
#include "shaders-cpu/pbr_shader.hpp"
#include "shaders-cpu/unlit_shader.hpp"

namespace rasterpipe {

class FrameShaders {
public:
    FrameShaders(const FrameLighting& lighting, bool orthographic, std::optional<ShadingModel> shading,
                 std::optional<DebugView> view, bool rawView)
        : lighting_(lighting),
          classic_{&lighting.lambertLights, orthographic},
          shading_(shading),
          view_(view),
          rawView_(rawView) {}

    // The shader that draws `material` in this frame.
    const FragmentShader& shaderFor(const Material& material);

private:
    const FragmentShader& shadingOf(const Material& material);

    const FrameLighting& lighting_;
    ClassicLighting classic_;
    std::optional<ShadingModel> shading_;
    std::optional<DebugView> view_;
    bool rawView_;
    std::deque<UnlitShader> unlit_;
    std::deque<LambertShader> lambert_;
    std::deque<MetallicRoughnessShader> metallicRoughness_;
    std::deque<FlatShader> flat_;
    std::deque<GouraudShader> gouraud_;
    std::deque<BlinnPhongShader> blinnPhong_;
    std::deque<NormalsView> normals_;
    std::deque<DepthView> depth_;
    std::deque<UvView> uv_;
    std::deque<WireframeView> wireframe_;
    std::deque<OverdrawView> overdraw_;
    std::deque<ClippedView> clipped_;
    std::deque<MipLevelView> mipLevel_;
    std::deque<FacingView> facing_;
};

// The shading model that draws `material` under `options` (its own unless --shader names one).
ShadingModel shadingModelOf(const Material& material, const RenderOptions& options);

// True when a view draws pictures of the lit colour (wireframe, clipped): the lights are needed.
bool viewShowsShading(std::optional<DebugView> view);

// What `view` changes in an instance's draw state: the views that write a quantity draw every
// material opaquely (Replace, depth written); overdraw adds (BlendMode::Add), which also turns
// the tiled back end's hidden-surface removal off.
void applyViewToDrawState(std::optional<DebugView> view, DrawState& state);

// The colour the framebuffer is cleared to: 0 for overdraw (its counts), else `background`.
Vec4f viewClearColor(std::optional<DebugView> view, Vec4f background);

// The view's whole-frame step after the last draw (overdraw's heat map, depth's ramp).
void finishView(std::optional<DebugView> view, Framebuffer& framebuffer, Vec4f background);

}  // namespace rasterpipe
