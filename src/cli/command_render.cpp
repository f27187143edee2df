// `rasterpipe render SCENE -o OUT.png [options]`: the whole pipeline, scene file to image.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/image/color.hpp>
#include <rasterpipe/image/image_encoding.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/image/tone_mapping.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/aov.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/stage_clock.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "camera_arguments.hpp"
#include "frame_statistics.hpp"
#include "shading_arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "output_template.hpp"
#include "reference_check.hpp"
#include "scene_warnings.hpp"
#include "standard_output.hpp"
#include "threshold_arguments.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kRenderFooter = R"(SCENE is a JSON scene (.json, docs/scene-format.md) or a glTF 2.0 file (.gltf, .glb).

Examples:
  rasterpipe render scenes/showcase.json -o showcase.png
  rasterpipe render model.glb -o model.png --width 512 --samples 4 --background '#00000000'
  rasterpipe render model.glb -o lit.png --shader pbr --tone-mapping pbr-neutral --exposure 1
  rasterpipe render model.glb -o model.exr --background transparent --aov depth,normal,albedo
  rasterpipe render scenes/showcase.json -o clipped.png --shader clipped
  rasterpipe render model.glb --reference golden/model.png --reference-fail 0.004
  rasterpipe render model.glb -o - --resolution 320x240 | display -
  rasterpipe render model.glb -o 'out/{model}-{camera}.png' --camera 1

--reference REF.png compares the render with REF by compare's metric (docs/compare.md); the
first time, when REF does not exist, it writes REF (and says so) and exits 0. On a failure it
writes REF.actual.png (the render) and REF.diff.png (the difference) beside REF and exits 1.

Exit codes: 0 written (or the render matches its reference), 1 the render differs from its
reference, 2 bad input or usage, or over a limit (nothing written), 3 internal error, 4 the
OpenImageIO module is missing (README.md, "Exit codes"))";

constexpr const char* kReferenceGroup = "Reference check (docs/golden-tests.md, \"One flag\")";

struct RenderCommandOptions {
    SceneArguments scene;
    CameraArguments camera;
    std::string outputPath;
    std::optional<Vec4f> background;
    int bitDepth = 0;        // 0: the format's default (image_encoding.hpp)
    std::vector<Aov> aovs;   // --aov, in the order given
    Precision precision = Precision::Double;
    TextureLodRule textureLod = kDefaultTextureLodRule;
    BackendOptions backend;
    ShadingArguments shading;
    bool stats = false;
    std::optional<ReferenceCheck> reference;  // --reference REF.png
    ReferenceCheck referenceSettings;         // its thresholds and --reference-update, given in any order
};

int runRender(const CLI::App& command, RenderCommandOptions& o);

}  // namespace

CommandRunner defineRenderCommand(CLI::App& command) {
    auto o = std::make_shared<RenderCommandOptions>();
    command.footer(kRenderFooter);
    addValueOption(command, "-o,--output", "OUT.png",
                   "the image to write (written atomically: no partial file, ever);\n"
                   "- for standard output; {model} and {camera} in the name are\n"
                   "replaced (README, \"Output names\"); optional with --reference",
                   o->outputPath);
    addSceneOptions(command, o->scene);
    addCameraOptions(command, o->camera);
    addValueOption(command, "--background", "COLOR",
                   "#RRGGBB or #RRGGBBAA (sRGB), or transparent (#00000000); with\n"
                   "alpha < FF the image has an alpha channel (0 where nothing is drawn)",
                   [o](const std::string& option, const std::string& text) {
                       o->background = text == "transparent" ? std::optional<Vec4f>(Vec4f{0, 0, 0, 0}) : parseHexColor(text);
                       if (!o->background) {
                           throw InputError("", option, "expected #RRGGBB, #RRGGBBAA or transparent, got '" + text + "'");
                       }
                   });
    addChoiceOption<int>(command, "--bit-depth",
                         "bits per sample: 8 (PNG's default), 16 (16-bit sRGB PNG; half\n"
                         "OpenEXR, .exr's default), 32 (float OpenEXR) (docs/shading.md)",
                         {{"8", 8}, {"16", 16}, {"32", 32}}, [o](int depth) { o->bitDepth = depth; })
        ->group("Output");
    addValueOption(command, "--aov", "depth,normal,albedo",
                   "also write OUT.depth.EXT, OUT.normal.EXT, OUT.albedo.EXT beside\n"
                   "the output: eye distance, eye-space normal, base colour (raw\n"
                   "values in .exr; pictures in .png; docs/shading.md, \"Outputs\")",
                   [o](const std::string& option, const std::string& text) {
                       o->aovs.clear();
                       std::size_t start = 0;
                       while (start <= text.size()) {
                           const std::size_t comma = std::min(text.find(',', start), text.size());
                           const std::string name = text.substr(start, comma - start);
                           std::optional<Aov> aov = aovNamed(name);
                           if (!aov) throw InputError("", option, "expected depth, normal or albedo, got '" + name + "'");
                           if (std::find(o->aovs.begin(), o->aovs.end(), *aov) == o->aovs.end()) o->aovs.push_back(*aov);
                           start = comma + 1;
                       }
                   })
        ->group("Output");
    addChoiceOption<Precision>(command, "--precision",
                               "double (default) composes transforms and eye-space positions in\n"
                               "double; float rounds world positions to float, to show the\n"
                               "single-precision jitter of scenes far from the origin",
                               {{"double", Precision::Double}, {"float", Precision::Float}},
                               [o](Precision precision) { o->precision = precision; });
    addTextureLodOption(command, o->textureLod);
    addShadingOptions(command, o->shading);
    addBackendOptions(command, o->backend);
    addFlag(command, "--stats",
            "print the time of each stage and what each stage did with the\n"
            "triangles and fragments (three lines after the summary; as --verbose)",
            o->stats)
        ->group("Output");
    addValueOption(command, "--reference", "REF.png",
                   "compare the render with REF.png (written when it does not exist yet);\n"
                   "exit 1 and write REF.actual.png and REF.diff.png beside it if they differ",
                   [o](const std::string&, const std::string& text) {
                       o->reference.emplace();
                       o->reference->reference = text;
                   })
        ->group(kReferenceGroup);
    addFlag(command, "--reference-update", "replace REF.png with the render (on purpose: the picture changed)",
            o->referenceSettings.update)
        ->group(kReferenceGroup);
    addThresholdOptions(command, o->referenceSettings.thresholds, "reference-", kReferenceGroup, "--reference-threshold");
    return [&command, o] { return runRender(command, *o); };
}

namespace {


int runRender(const CLI::App& command, RenderCommandOptions& o) {
    rejectExtraWords(command, "render", "only one scene can be rendered at a time");
    if (o.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe render --help')");
    if (o.reference) {
        o.reference->thresholds = o.referenceSettings.thresholds;
        o.reference->update = o.referenceSettings.update;
        validateReferenceCheck(*o.reference);
    } else if (o.referenceSettings.update) {
        throw InputError("", "--reference-update", "needs --reference REF.png");
    }
    if (o.outputPath.empty() && !o.reference) throw InputError("", "", "no output given: use -o OUT.png (or --reference REF.png)");
    o.stats = o.stats || verbose();
    // {model} and {camera} (output_template.hpp); "-" is standard output (standard_output.hpp),
    // and then the summary and statistics go to standard error.
    o.outputPath = expandOutputTemplate(o.outputPath, outputTemplateValues(o.scene.path, o.scene.gltf.camera));
    const bool toStandardOutput = o.outputPath == kStandardOutputName;
    if (toStandardOutput && o.reference) throw InputError("", "-o", "- and --reference: the comparison's report takes standard output; write the render to a file");
    if (toStandardOutput) requirePipedStandardOutput("-o");
    std::ostream& report = toStandardOutput ? std::cerr : std::cout;
    std::filesystem::path scenePath = o.scene.path;
    std::filesystem::path outputPath = o.outputPath;
    if (!o.outputPath.empty() && !toStandardOutput) {
        if (!outputPath.parent_path().empty() && !std::filesystem::is_directory(outputPath.parent_path())) {
            throw InputError(o.outputPath, "", "the output directory does not exist");
        }
        if (!hasExtension(outputPath, {".png", ".exr", ".tif", ".tiff"})) {
            throw InputError(o.outputPath, "", "the output must be a .png, .exr or .tif file");
        }
    }

    auto start = std::chrono::steady_clock::now();
    MemoryBudget budget = makeMemoryBudget(o.scene.maxMemory);
    o.scene.gltf.input.memory = &budget;
    Scene scene = loadSceneFile(scenePath, o.scene.gltf, o.scene.size, o.scene.animation);
    printSceneWarnings("render", scene);
    CameraSetup(o.camera, scene).apply(scene);
    if (o.background) scene.background = srgbToLinear(*o.background);

    ThreadLimit threadLimit(o.backend.threads);
    RenderOptions renderOptions;
    renderOptions.backendKind = o.backend.backend;
    renderOptions.hideSurfaces = o.backend.hideSurfaces;
    renderOptions.precision = o.precision;
    renderOptions.textureLod = o.textureLod;
    renderOptions.measureTimes = o.stats;
    renderOptions.memory = &budget;
    applyShadingArguments(o.shading, scene, renderOptions);
    RenderResult result = renderScene(scene, renderOptions);
    printRenderWarnings("render", scene, result.counts);
    bool withAlpha = scene.background.w < 1.0f;
    // Checked before rendering, so that a depth the format cannot hold writes nothing.
    const ImageEncoding encoding =
        imageEncodingFor(o.outputPath.empty() || toStandardOutput ? std::filesystem::path("stdout.png") : outputPath, o.bitDepth, withAlpha);
    if ((o.reference || toStandardOutput) && encoding.format != SampleFormat::Unorm8) {
        throw InputError("", o.reference ? "--reference" : "-o", "writes 8-bit PNGs: no --bit-depth 16, no .exr");
    }
    OutputTimes outputTimes;
    auto stageStart = StageClock::now();
    LinearImage resolved = result.framebuffer.resolve();
    outputTimes.resolveMs = millisecondsSince(stageStart);
    toneMapImage(resolved, o.shading.toneMapping, o.shading.exposureEv);
    stageStart = StageClock::now();
    int exitCode = kExitSuccess;
    if (encoding.format == SampleFormat::Unorm8) {
        // The 8-bit path as it always was: libpng for PNG, timed encode and write.
        Srgb8Image encoded = encodeToSrgb8(resolved, withAlpha);
        outputTimes.encodeMs = millisecondsSince(stageStart);
        stageStart = StageClock::now();
        if (toStandardOutput) writeSrgb8PngToStandardOutput(encoded);
        else if (!o.outputPath.empty()) writeSrgb8Image(outputPath, encoded);
        if (o.reference) exitCode = checkAgainstReference(*o.reference, encoded);
    } else {
        writeImage(outputPath, resolved, encoding);  // 16-bit and OpenEXR: encode and write in one
    }
    outputTimes.writeMs = millisecondsSince(stageStart);
    for (Aov aov : o.aovs) {
        if (o.outputPath.empty()) break;  // --reference alone: AOVs are named after -o
        const bool linearFile = encoding.linear();
        writeImage(aovPath(outputPath, aov), renderAov(scene, renderOptions, aov, linearFile), encoding);
    }
    auto elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!quiet()) {
        report << "rasterpipe render: " << (o.outputPath.empty() ? "rendered" : "wrote " + o.outputPath) << " (" << scene.width << "x" << scene.height << ", "
                  << scene.samples << (scene.samples == 1 ? " sample" : " samples") << ", "
                  << result.counts.trianglesSubmitted << " triangles, " << result.counts.trianglesClipped
                  << " clipped, " << result.counts.piecesBackFacing << " back-facing, " << static_cast<long>(elapsed)
                  << " ms)\n";
    }
    if (o.stats) printFrameStatistics(report, result, outputTimes);
    return exitCode;
}

}  // namespace

}  // namespace rasterpipe::cli
