#include "frame_shaders.hpp"

namespace rasterpipe {

ShadingModel shadingModelOf(const Material& material, const RenderOptions& options) {
    return options.shading.value_or(material.shading);
}

const FragmentShader& FrameShaders::shadingOf(const Material& material) {
    switch (shading_.value_or(material.shading)) {
        case ShadingModel::Unlit: return unlit_.emplace_back(material);
        case ShadingModel::Lambert: return lambert_.emplace_back(material, lighting_.lambertLights);
        case ShadingModel::MetallicRoughness: return metallicRoughness_.emplace_back(material, lighting_.metallicRoughness);
        case ShadingModel::Flat: return flat_.emplace_back(material, classic_);
        case ShadingModel::Gouraud: return gouraud_.emplace_back(material, classic_);
        case ShadingModel::BlinnPhong: return blinnPhong_.emplace_back(material, classic_);
    }
    return unlit_.emplace_back(material);
}

const FragmentShader& FrameShaders::shaderFor(const Material& material) {
    if (!view_) return shadingOf(material);
    switch (*view_) {
        case DebugView::Normals: return normals_.emplace_back(material, rawView_);
        case DebugView::Depth: return depth_.emplace_back(material);
        case DebugView::Uv: return uv_.emplace_back(material);
        case DebugView::Wireframe: return wireframe_.emplace_back(shadingOf(material));
        case DebugView::Overdraw: return overdraw_.emplace_back(material);
        case DebugView::Clipped: return clipped_.emplace_back(shadingOf(material));
        case DebugView::MipLevel: return mipLevel_.emplace_back(material);
        case DebugView::Facing: return facing_.emplace_back(material);
    }
    return shadingOf(material);
}

bool viewShowsShading(std::optional<DebugView> view) {
    return !view || *view == DebugView::Wireframe || *view == DebugView::Clipped;
}

void applyViewToDrawState(std::optional<DebugView> view, DrawState& state) {
    if (viewShowsShading(view)) return;
    state.blend = *view == DebugView::Overdraw ? BlendMode::Add : BlendMode::Replace;
    state.depthWrite = true;
}

Vec4f viewClearColor(std::optional<DebugView> view, Vec4f background) {
    return view == DebugView::Overdraw ? Vec4f{0, 0, 0, 0} : background;
}

void finishView(std::optional<DebugView> view, Framebuffer& framebuffer, Vec4f background) {
    if (view == DebugView::Overdraw) finishOverdrawView(framebuffer, background);
    else if (view == DebugView::Depth) finishDepthView(framebuffer);
}

}  // namespace rasterpipe
