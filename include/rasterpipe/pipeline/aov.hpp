// Extra images of a render, written next to the main one (`--aov depth,normal,albedo`;
// docs/shading.md, "Outputs"): each is the scene drawn again with one quantity as colour.
//
// Implements: the names, where each file goes (OUT.depth.EXT beside OUT.EXT: the same folder,
// the same format), and the render of each:
// - depth: the eye-space distance along −Z; in OpenEXR the distance itself (scene units, 0
//   where nothing was drawn), in other formats the depth view's grey ramp (near white);
// - normal: the shading normal in eye space; in OpenEXR the unit vector, otherwise n · ½ + ½;
// - albedo: the base colour (factor × texture × COLOR_0), linear in OpenEXR, sRGB otherwise.
// None is lit, tone mapped or exposed, and each has a transparent black background.
// Does not implement: AOVs from one pass (each is a render of its own: simple, and exact for
// the depth and normal of the frontmost surface; costs a render per AOV).
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/pipeline/render.hpp>

namespace rasterpipe {

enum class Aov { Depth, Normal, Albedo };

constexpr const char* aovName(Aov aov) {
    switch (aov) {
        case Aov::Depth: return "depth";
        case Aov::Normal: return "normal";
        case Aov::Albedo: return "albedo";
    }
    return "?";
}

// The AOV named `name` ("depth", "normal", "albedo"), or nothing.
std::optional<Aov> aovNamed(std::string_view name);

// OUT.EXT → OUT.NAME.EXT: out.png → out.depth.png, frames/0001.exr → frames/0001.normal.exr.
std::filesystem::path aovPath(const std::filesystem::path& output, Aov aov);

// The AOV of `scene` as a resolved linear image, rendered with `options` (its back end,
// precision, LOD rule, …) but its own shader; `linearFile`: for an OpenEXR file (the raw values).
LinearImage renderAov(const Scene& scene, const RenderOptions& options, Aov aov, bool linearFile);

}  // namespace rasterpipe
