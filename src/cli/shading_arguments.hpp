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
#include <rasterpipe/scene/scene.hpp>

#include "arguments.hpp"

namespace rasterpipe::cli {

struct ShadingArguments {
    LightSelection lights = LightSelection::File;
    std::optional<ShadingModel> shader;
    std::string environmentPath;  // empty: none
    float environmentIntensity = 1;
    double environmentRotationDegrees = 0;
    bool environmentBackground = false;
    ToneMapper toneMapping = ToneMapper::None;
    double exposureEv = 0;
};

// Consumes `word` (and its value) when it is one of ShadingArguments; false otherwise.
bool parseShadingOption(const std::string& word, ArgumentCursor& cursor, ShadingArguments& options);

// Loads the environment, if any, into `scene` and sets `options`' lights and shader.
void applyShadingArguments(const ShadingArguments& arguments, Scene& scene, RenderOptions& options);

// The help text of ShadingArguments, the same for every command.
inline constexpr const char* kShadingOptionsUsage =
    R"(  --lights file|default|none
                           file (default): the scene's lights, or the default lighting
                           when it has none; default: the default lighting whatever the
                           scene has (the studio environment for PBR materials); none: no
                           light, only emission (docs/shading.md)
  --shader pbr|lambert|unlit
                           draw every material with this shader instead of its own
  --environment FILE.hdr|FILE.exr
                           image-based lighting from an equirectangular image (linear)
  --environment-intensity X   scale the environment's radiance (default 1)
  --environment-rotation DEG  turn the environment about +Y (default 0)
  --environment-background    draw the environment behind the scene
  --tone-mapping none|pbr-neutral|aces|agx
                           linear → display: none (default: the linear result, clamped),
                           Khronos PBR Neutral, ACES (Hill's fit), AgX (minimal AgX)
  --exposure EV            scale linear colour by 2^EV before tone mapping (default 0)
)";

}  // namespace rasterpipe::cli
