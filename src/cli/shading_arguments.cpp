#include "shading_arguments.hpp"

#include <cmath>
#include <memory>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>
#include <rasterpipe/scene/environment_light.hpp>

namespace rasterpipe::cli {

namespace {

// The largest |EV| accepted: 2^±64 spans any sensible scene and keeps the scale finite.
constexpr double kMaxExposureEv = 64;

}  // namespace

void addShadingOptions(CLI::App& command, ShadingArguments& o) {
    addChoiceOption<LightSelection>(command, "--lights",
                                    "file (default): the scene's lights, or the default lighting\n"
                                    "when it has none; default: the default lighting whatever the\n"
                                    "scene has (the studio environment for PBR materials); none: no\n"
                                    "light, only emission (docs/shading.md)",
                                    {{"file", LightSelection::File}, {"default", LightSelection::Default}, {"none", LightSelection::None}},
                                    [&o](LightSelection lights) { o.lights = lights; })
        ->group(kShadingGroup);
    std::vector<std::pair<std::string, ShaderChoice>> shaders;
    for (const char* name : kShaderChoiceNameList) shaders.emplace_back(name, *shaderChoiceNamed(name));
    addChoiceOption<ShaderChoice>(command, "--shader",
                                  "draw every material with this shader instead of its own (pbr,\n"
                                  "lambert, unlit, flat, gouraud, blinn-phong), or show a debug\n"
                                  "view (normals, depth, uv, wireframe, overdraw, clipped,\n"
                                  "mip-level, facing; docs/shading.md)",
                                  std::move(shaders),
                                  [&o](ShaderChoice choice) {
                                      o.shader = choice.shading;
                                      o.view = choice.view;
                                  })
        ->group(kShadingGroup);
    addValueOption(command, "--environment", "FILE.hdr|FILE.exr",
                   "image-based lighting from an equirectangular image (linear)", o.environmentPath)
        ->group(kShadingGroup);
    addValueOption(command, "--environment-intensity", "X", "scale the environment's radiance (default 1)",
                   [&o](const std::string& option, const std::string& text) {
                       double v = parseDouble(option, text);
                       if (!(v >= 0) || !std::isfinite(v)) throw InputError("", option, "must be a finite number ≥ 0");
                       o.environmentIntensity = static_cast<float>(v);
                   })
        ->group(kShadingGroup);
    addValueOption(command, "--environment-rotation", "DEG", "turn the environment about +Y (default 0)",
                   [&o](const std::string& option, const std::string& text) {
                       o.environmentRotationDegrees = parseDouble(option, text);
                   })
        ->group(kShadingGroup);
    addFlag(command, "--environment-background", "draw the environment behind the scene", o.environmentBackground)
        ->group(kShadingGroup);
    std::vector<std::pair<std::string, ToneMapper>> mappers;
    for (ToneMapper m : {ToneMapper::None, ToneMapper::PbrNeutral, ToneMapper::Aces, ToneMapper::Agx}) {
        mappers.emplace_back(toneMapperName(m), m);
    }
    addChoiceOption<ToneMapper>(command, "--tone-mapping",
                                "linear → display: none (default: the linear result, clamped),\n"
                                "Khronos PBR Neutral, ACES (Hill's fit), AgX (minimal AgX)",
                                std::move(mappers), [&o](ToneMapper m) { o.toneMapping = m; })
        ->group(kShadingGroup);
    addValueOption(command, "--exposure", "EV", "scale linear colour by 2^EV before tone mapping (default 0)",
                   [&o](const std::string& option, const std::string& text) {
                       o.exposureEv = parseDouble(option, text);
                       if (!(std::abs(o.exposureEv) <= kMaxExposureEv)) throw InputError("", option, "must be within ±64 EV");
                   })
        ->group(kShadingGroup);
}

void applyShadingArguments(const ShadingArguments& arguments, Scene& scene, RenderOptions& options) {
    options.lights = arguments.lights;
    options.shading = arguments.shader;
    options.view = arguments.view;
    if (arguments.environmentBackground && arguments.environmentPath.empty()) {
        throw InputError("", "--environment-background", "needs --environment FILE");
    }
    if (arguments.environmentPath.empty()) return;
    DecodedImage decoded = oiioModule("to read the --environment image").readLinearImageFile(arguments.environmentPath);
    if (decoded.width < 2) throw InputError(arguments.environmentPath, "", "an environment must be at least 2 pixels wide");
    EnvironmentImage image;
    image.width = decoded.width;
    image.height = decoded.height;
    image.texels.resize(static_cast<std::size_t>(decoded.width) * decoded.height);
    for (std::size_t i = 0; i < image.texels.size(); ++i) {
        Vec3f t{decoded.values[i * 3], decoded.values[i * 3 + 1], decoded.values[i * 3 + 2]};
        for (int c = 0; c < 3; ++c) {
            if (!std::isfinite(t[static_cast<std::size_t>(c)]) || t[static_cast<std::size_t>(c)] < 0) t[static_cast<std::size_t>(c)] = 0;
        }
        image.texels[i] = t;
    }
    scene.environment = std::make_shared<EnvironmentLight>(image, arguments.environmentIntensity,
                                                           static_cast<float>(radians(arguments.environmentRotationDegrees)));
    scene.environmentBackground = arguments.environmentBackground;
}

}  // namespace rasterpipe::cli
