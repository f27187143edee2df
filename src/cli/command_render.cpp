// `rasterpipe render SCENE -o OUT.png [options]`: the whole pipeline, scene file to image.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <rasterpipe/gltf/gltf_scene.hpp>
#include <rasterpipe/image/color.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/image/tone_mapping.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/stage_clock.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "frame_statistics.hpp"
#include "shading_arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "scene_warnings.hpp"

namespace rasterpipe::cli {

namespace {

const std::string kRenderUsage = R"(usage: rasterpipe render SCENE -o OUT.png [options]

SCENE is a JSON scene (.json, docs/scene-format.md) or a glTF 2.0 file (.gltf, .glb).

options:
  -o, --output OUT.png     the image to write (written atomically: no partial file, ever)
  --width W, --height H    image size in pixels (1..16384); giving only one keeps the
                           scene's aspect ratio
  --samples N              samples per pixel: 1 (no anti-aliasing), 2, 4, 8 or 16
  --background COLOR       #RRGGBB or #RRGGBBAA (sRGB); with alpha < FF the PNG has alpha
  --precision double|float double (default) composes transforms and eye-space positions in
                           double; float rounds world positions to float, to show the
                           single-precision jitter of scenes far from the origin
  --texture-lod llvmpipe|quad|pixel
                           how a texture's level of detail is chosen: llvmpipe (default)
                           once per 2x2 pixel quad with Mesa llvmpipe's log2 approximation,
                           so that --samples 1 renders match llvmpipe pixel for pixel; quad
                           the same with an exact log2, as GPUs do; pixel by the GL formula
                           from each pixel's own derivatives (docs/scene-format.md)
)" + std::string(kShadingOptionsUsage) + std::string(kBackendOptionsUsage) + R"(  --scene N                glTF: render scene N instead of the default scene
  --camera N|NAME          glTF: use camera N (index) or NAME instead of the first one
)" + std::string(kAnimationOptionsUsage) + std::string(kInputOptionsUsage) + R"(  --stats                  print the time of each stage and what each stage did with the
                           triangles and fragments (three lines after the summary)
  -q, --quiet              print nothing on success

exit codes: 0 written, 2 bad input or usage, or over a limit (nothing written), 3 internal
error, 4 the OpenImageIO module is missing (README.md, "Exit codes")
)";

struct RenderCommandOptions {
    std::string scenePath;
    std::string outputPath;
    std::optional<int> width, height, samples;
    std::optional<Vec4f> background;
    Precision precision = Precision::Double;
    TextureLodRule textureLod = kDefaultTextureLodRule;
    BackendOptions backend;
    ShadingArguments shading;
    GltfLoadOptions gltf;
    std::optional<std::uint64_t> maxMemory;
    AnimationChoice animation;
    bool quiet = false;
    bool stats = false;
};

RenderCommandOptions parseRenderArguments(const Arguments& args) {
    RenderCommandOptions o;
    ArgumentCursor cursor(args);
    while (!cursor.done()) {
        std::string word = cursor.next();
        if (word == "-o" || word == "--output") {
            o.outputPath = cursor.valueFor(word);
        } else if (word == "--width") {
            o.width = ArgumentCursor::parseImageDimension(word, cursor.valueFor(word));
        } else if (word == "--height") {
            o.height = ArgumentCursor::parseImageDimension(word, cursor.valueFor(word));
        } else if (word == "--samples") {
            o.samples = ArgumentCursor::parsePositiveInt(word, cursor.valueFor(word));
            if (!isSupportedSampleCount(*o.samples)) throw InputError("", word, "must be 1, 2, 4, 8 or 16");
        } else if (word == "--background") {
            std::string text = cursor.valueFor(word);
            o.background = parseHexColor(text);
            if (!o.background) throw InputError("", word, "expected #RRGGBB or #RRGGBBAA, got '" + text + "'");
        } else if (word == "--precision") {
            std::string text = cursor.valueFor(word);
            if (text != "double" && text != "float") throw InputError("", word, "expected double or float, got '" + text + "'");
            o.precision = text == "float" ? Precision::Float : Precision::Double;
        } else if (word == "--texture-lod") {
            o.textureLod = ArgumentCursor::parseTextureLodRule(word, cursor.valueFor(word));
        } else if (parseBackendOption(word, cursor, o.backend)) {
        } else if (cursor.takeInputArgument(word, o.gltf.input, o.maxMemory)) {
        } else if (parseShadingOption(word, cursor, o.shading)) {
        } else if (word == "--scene") {
            std::string text = cursor.valueFor(word);
            if (text == "0") o.gltf.sceneIndex = 0;
            else o.gltf.sceneIndex = ArgumentCursor::parsePositiveInt(word, text);
        } else if (word == "--camera") {
            o.gltf.camera = cursor.valueFor(word);
        } else if (parseAnimationOption(word, cursor, o.animation)) {
        } else if (word == "--stats") {
            o.stats = true;
        } else if (word == "-q" || word == "--quiet") {
            o.quiet = true;
        } else if (!word.empty() && word[0] == '-') {
            throw InputError("", word, "unknown option (see 'rasterpipe render --help')");
        } else if (o.scenePath.empty()) {
            o.scenePath = word;
        } else {
            throw InputError("", word, "unexpected argument: only one scene can be rendered at a time");
        }
    }
    if (o.scenePath.empty()) throw InputError("", "", "no scene given (see 'rasterpipe render --help')");
    if (o.outputPath.empty()) throw InputError("", "", "no output given: use -o OUT.png");
    return o;
}

}  // namespace

int runRender(const Arguments& args) {
    if (wantsHelp(args)) {
        std::cout << kRenderUsage;
        return kExitSuccess;
    }
    RenderCommandOptions o = parseRenderArguments(args);
    std::filesystem::path scenePath = o.scenePath;
    std::filesystem::path outputPath = o.outputPath;
    if (!outputPath.parent_path().empty() && !std::filesystem::is_directory(outputPath.parent_path())) {
        throw InputError(o.outputPath, "", "the output directory does not exist");
    }
    if (!hasExtension(outputPath, {".png"})) throw InputError(o.outputPath, "", "the output must be a .png file");

    auto start = std::chrono::steady_clock::now();
    MemoryBudget budget = makeMemoryBudget(o.maxMemory);
    o.gltf.input.memory = &budget;
    Scene scene = loadSceneFile(scenePath, o.gltf, {o.width, o.height, o.samples}, o.animation);
    printSceneWarnings("render", scene);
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
    OutputTimes outputTimes;
    auto stageStart = StageClock::now();
    LinearImage resolved = result.framebuffer.resolve();
    outputTimes.resolveMs = millisecondsSince(stageStart);
    toneMapImage(resolved, o.shading.toneMapping, o.shading.exposureEv);
    stageStart = StageClock::now();
    Srgb8Image encoded = encodeToSrgb8(resolved, withAlpha);
    outputTimes.encodeMs = millisecondsSince(stageStart);
    stageStart = StageClock::now();
    writeSrgb8Image(outputPath, encoded);
    outputTimes.writeMs = millisecondsSince(stageStart);
    auto elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet) {
        std::cout << "rasterpipe render: wrote " << o.outputPath << " (" << scene.width << "x" << scene.height << ", "
                  << scene.samples << (scene.samples == 1 ? " sample" : " samples") << ", "
                  << result.counts.trianglesSubmitted << " triangles, " << result.counts.trianglesClipped
                  << " clipped, " << result.counts.piecesBackFacing << " back-facing, " << static_cast<long>(elapsed)
                  << " ms)\n";
    }
    if (o.stats) printFrameStatistics(std::cout, result, outputTimes);
    return kExitSuccess;
}

}  // namespace rasterpipe::cli
