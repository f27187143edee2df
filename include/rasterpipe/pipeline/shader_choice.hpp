// What `--shader NAME` draws every material with: one of the shading models of material.hpp,
// or a debug view (docs/shading.md, "Debug views").
//
// Implements: the debug views' enumeration, the names on the command line and their parsing.
// Does not implement: the shaders (shaders-cpu/), or how a view changes a frame's draw state
// and post-processing (render.cpp).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <rasterpipe/scene/material.hpp>

namespace rasterpipe {

// A debug view: a picture of one quantity of the pipeline instead of the lit colour.
// - Normals: the shading normal (eye space) as colour, n · ½ + ½ in the 8-bit values;
// - Depth: eye-space distance along −Z, near white to far black over the frame's range;
// - Uv: TEXCOORD_0's fractional part, (fract u, fract v, 0) in the 8-bit values;
// - Wireframe: the material's shading with the edges of every drawn triangle over it;
// - Overdraw: a heat map of how many fragments passed the depth test at each pixel;
// - Clipped: triangles the frustum clipper cut in a highlight colour, the rest shaded;
// - MipLevel: a colour per level of detail of the base colour texture;
// - Facing: front faces blue, back faces red.
enum class DebugView { Normals, Depth, Uv, Wireframe, Overdraw, Clipped, MipLevel, Facing };

constexpr const char* debugViewName(DebugView view) {
    switch (view) {
        case DebugView::Normals: return "normals";
        case DebugView::Depth: return "depth";
        case DebugView::Uv: return "uv";
        case DebugView::Wireframe: return "wireframe";
        case DebugView::Overdraw: return "overdraw";
        case DebugView::Clipped: return "clipped";
        case DebugView::MipLevel: return "mip-level";
        case DebugView::Facing: return "facing";
    }
    return "?";
}

// The choice of --shader: a shading model for every material, or a debug view (each
// material then keeps its own model where the view shows shading: wireframe, clipped).
struct ShaderChoice {
    std::optional<ShadingModel> shading;
    std::optional<DebugView> view;
};

// Every name --shader accepts, in the order the help lists them.
inline constexpr std::array<const char*, 14> kShaderChoiceNameList = {
    "pbr", "lambert", "unlit", "flat", "gouraud", "blinn-phong", "normals",
    "depth", "uv", "wireframe", "overdraw", "clipped", "mip-level", "facing"};
// The same, comma-separated, for messages.
inline constexpr const char* kShaderChoiceNames =
    "pbr, lambert, unlit, flat, gouraud, blinn-phong, normals, depth, uv, wireframe, overdraw, clipped, mip-level, facing";

// The choice named `name` (one of kShaderChoiceNames), or nothing.
inline std::optional<ShaderChoice> shaderChoiceNamed(std::string_view name) {
    for (ShadingModel m : {ShadingModel::MetallicRoughness, ShadingModel::Lambert, ShadingModel::Unlit, ShadingModel::Flat,
                           ShadingModel::Gouraud, ShadingModel::BlinnPhong}) {
        if (name == shadingModelName(m)) return ShaderChoice{m, std::nullopt};
    }
    for (DebugView v : {DebugView::Normals, DebugView::Depth, DebugView::Uv, DebugView::Wireframe, DebugView::Overdraw,
                        DebugView::Clipped, DebugView::MipLevel, DebugView::Facing}) {
        if (name == debugViewName(v)) return ShaderChoice{std::nullopt, v};
    }
    return std::nullopt;
}

}  // namespace rasterpipe
