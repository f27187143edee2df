// `rasterpipe stages SCENE -o DIR`: one picture per space of the pipeline, with a legend,
// and a JSON file of every stage's vertex data (debug/stage_pictures.hpp,
// debug/stage_recorder.hpp; docs/debugging.md shows them).
#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <rasterpipe/debug/stage_pictures.hpp>
#include <rasterpipe/debug/stage_recorder.hpp>
#include <rasterpipe/debug/trace_target.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "camera_arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_timing.hpp"
#include "scene_warnings.hpp"
#include "shading_arguments.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kStagesFooter = R"(Renders SCENE and writes into DIR (created when it does not exist):
  1-world.png    world space from an overview camera: the scene, the eye and its frustum
  2-eye.png      eye space: the eye at the origin looking down -z, seen from the side
  3-ndc.png      clip space after the divide: the NDC cube, what clipping kept in the
                 objects' colours and what it cut away in red
  4-screen.png   screen space: the final image with every triangle's outline
  stages.json    every stage's vertex data: object, world, eye, clip (with outcodes),
                 clipped polygons (weights, planes), NDC, screen, fan pieces and culling
Without --width and --height the pictures keep the scene's aspect ratio, fitted to 400x300.

Examples:
  rasterpipe stages scenes/debug/two-triangles.json -o stages/
  rasterpipe stages model.glb -o stages/ --width 800 --force

Exit codes: 0 written, 2 bad input or usage (nothing written), or over a limit, 3 internal
error, 4 the OpenImageIO module is missing (README.md, "Exit codes"))";

// Every file stages writes: its own files, the only ones it ever replaces.
const char* const kStagesFiles[] = {"1-world.png", "2-eye.png", "3-ndc.png", "4-screen.png", "stages.json"};

// Pictures small enough for golden tests and a glance, large enough for the legend.
constexpr int kDefaultMaxWidth = 400;
constexpr int kDefaultMaxHeight = 300;

struct StagesOptions {
    SceneArguments scene;
    CameraArguments camera;
    std::string outputDir;
    BackendOptions backend;
    ShadingArguments shading;
    bool force = false;
};

// True when `file` is a stages.json that `stages` wrote: an object with the keys it writes
// (debug/stage_recorder.hpp, formatStageDataJson).
bool isStagesData(const std::filesystem::path& file) {
    std::ifstream in(file);
    nlohmann::json data = nlohmann::json::parse(in, nullptr, false);
    return !data.is_discarded() && data.is_object() && data.contains("scene") && data.contains("world_to_eye") &&
           data.contains("eye_to_clip");
}

// Creates `dir` when it does not exist; refuses (InputError) to replace a file of stages'
// names in a folder that is not an earlier stages output, unless `force`.
void prepareOutputFolder(const std::filesystem::path& dir, bool force) {
    std::error_code error;
    if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
        throw InputError(dir.string(), "", "exists and is not a folder");
    }
    if (!std::filesystem::exists(dir, error)) {
        std::filesystem::create_directories(dir, error);
        if (error) throw InputError(dir.string(), "", "cannot create the output folder: " + error.message());
        return;
    }
    if (force || isStagesData(dir / "stages.json")) return;
    for (const char* name : kStagesFiles) {
        if (std::filesystem::exists(std::filesystem::symlink_status(dir / name, error))) {
            throw InputError((dir / name).string(), "", "exists, and " + dir.string() +
                                                            " is not an earlier stages output (its stages.json is missing or "
                                                            "not one stages wrote): use --force to replace it");
        }
    }
}

int runStages(const CLI::App& command, StagesOptions& o);

}  // namespace

CommandRunner defineStagesCommand(CLI::App& command) {
    auto o = std::make_shared<StagesOptions>();
    command.footer(kStagesFooter);
    addValueOption(command, "-o,--output", "DIR", "the folder to write into (created when it does not exist)", o->outputDir);
    addFlag(command, "--force",
            "replace files of the five names above even when DIR is not an\n"
            "earlier stages output (without it, stages replaces them only when\n"
            "DIR/stages.json is one it wrote; other files are never touched)",
            o->force);
    addSceneOptions(command, o->scene);
    addCameraOptions(command, o->camera);
    addBackendOptions(command, o->backend);
    addShadingOptions(command, o->shading);
    return [&command, o] { return runStages(command, *o); };
}

namespace {

int runStages(const CLI::App& command, StagesOptions& o) {
    rejectExtraWords(command, "stages", "only one scene at a time");
    if (o.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe stages --help')");
    if (o.outputDir.empty()) throw InputError("", "", "no output directory given: use -o DIR");
    std::filesystem::path dir = o.outputDir;

    MemoryBudget budget = makeMemoryBudget(o.scene.maxMemory);
    o.scene.gltf.input.memory = &budget;
    auto loadStart = std::chrono::steady_clock::now();
    Scene scene = loadSceneFile(o.scene.path, o.scene.gltf, o.scene.animation);
    printSceneWarnings("stages", scene);
    if (verbose()) std::cerr << "rasterpipe stages: loaded " << o.scene.path << " in " << millisecondsSince(loadStart) << " ms\n";
    std::optional<int> width = o.scene.size.width, height = o.scene.size.height;
    double aspect = static_cast<double>(scene.width) / scene.height;
    if (width && !height) height = std::max(1, static_cast<int>(std::lround(*width / aspect)));
    if (height && !width) width = std::max(1, static_cast<int>(std::lround(*height * aspect)));
    if (!width) {
        // Fit the box both ways: a tiny scene is enlarged so that the legend fits.
        double fit = std::min(kDefaultMaxWidth / static_cast<double>(scene.width),
                              kDefaultMaxHeight / static_cast<double>(scene.height));
        width = std::max(1, static_cast<int>(std::lround(scene.width * fit)));
        height = std::max(1, static_cast<int>(std::lround(scene.height * fit)));
    }
    scene.width = *width;
    scene.height = *height;
    if (o.scene.size.samples) scene.samples = *o.scene.size.samples;
    CameraSetup(o.camera, scene).apply(scene);

    ThreadLimit threadLimit(o.backend.threads);
    debug::StageRecorder recorder;
    RenderOptions options;
    options.observer = &recorder;
    options.backendKind = o.backend.backend;
    options.memory = &budget;
    auto renderStart = std::chrono::steady_clock::now();
    applyShadingArguments(o.shading, scene, options);
    RenderResult result = renderScene(scene, options);
    printRenderWarnings("stages", scene, result.counts);
    if (verbose()) std::cerr << "rasterpipe stages: rendered and recorded the frame in " << millisecondsSince(renderStart) << " ms\n";
    std::vector<debug::StagePicture> pictures = debug::makeStagePictures(
        scene, recorder.recording(), result.framebuffer, o.shading.toneMapping, o.shading.exposureEv);
    for (const debug::StagePicture& picture : pictures) {
        if (std::find(std::begin(kStagesFiles), std::end(kStagesFiles), picture.fileName) == std::end(kStagesFiles)) {
            throw std::logic_error("stages would write " + picture.fileName + ", which kStagesFiles does not list");
        }
    }
    // Only now, with everything to write in hand, is the folder created or checked.
    prepareOutputFolder(dir, o.force);
    for (const debug::StagePicture& picture : pictures) writeSrgb8Image(dir / picture.fileName, picture.image);
    writeTextFileAtomically(dir / "stages.json", debug::formatStageDataJson(recorder.recording(), o.scene.path));
    if (!quiet()) {
        std::cout << "rasterpipe stages: wrote";
        for (const debug::StagePicture& picture : pictures) std::cout << " " << picture.fileName;
        std::cout << " and stages.json to " << o.outputDir << " (" << scene.width << "x" << scene.height << ")\n";
    }
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
