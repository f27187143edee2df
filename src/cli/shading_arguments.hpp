// The options every rendering command shares that say how a scene is lit and shaded and how
// its linear colour becomes the picture: --lights, --shader, --environment and its
// companions, --tone-mapping, --exposure (docs/shading.md).
//
// Implements: parsing them, loading the environment (through the OpenImageIO module: the
// executable does not link OpenImageIO), and putting them into the Scene and RenderOptions.
// Does not implement: the lighting or tone mapping themselves (src/pipeline, src/image).
#pragma once

#include <optional>
#include <string>

#include <rasterpipe/image/tone_mapping.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/pipeline/shader_choice.hpp>
#include <rasterpipe/scene/scene.hpp>

#include "arguments.hpp"

namespace rasterpipe::cli {

struct ShadingArguments {
    LightSelection lights = LightSelection::File;
    std::optional<ShadingModel> shader;
    std::optional<DebugView> view;  // --shader naming a debug view (pipeline/shader_choice.hpp)
    std::string environmentPath;  // empty: none
    float environmentIntensity = 1;
    double environmentRotationDegrees = 0;
    bool environmentBackground = false;
    ToneMapper toneMapping = ToneMapper::None;
    double exposureEv = 0;
};

// Adds --lights, --shader, --environment, --environment-intensity, --environment-rotation,
// --environment-background, --tone-mapping and --exposure to `command`, into `options`.
void addShadingOptions(CLI::App& command, ShadingArguments& options);

// Loads the environment, if any, into `scene` and sets `options`' lights, shader and view.
void applyShadingArguments(const ShadingArguments& arguments, Scene& scene, RenderOptions& options);

}  // namespace rasterpipe::cli
