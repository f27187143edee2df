// `rasterpipe stages SCENE -o DIR`: one picture per space of the pipeline, with a legend,
// and a JSON file of every stage's vertex data (debug/stage_pictures.hpp,
// debug/stage_recorder.hpp; docs/debugging.md shows them).
#include <algorithm>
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
#include "commands.hpp"
#include "exit_codes.hpp"
#include "scene_warnings.hpp"

namespace rasterpipe::cli {

namespace {

const std::string kStagesUsage = R"(usage: rasterpipe stages SCENE -o DIR [options]

Renders SCENE and writes into DIR (created when it does not exist):
  1-world.png    world space from an overview camera: the scene, the eye and its frustum
  2-eye.png      eye space: the eye at the origin looking down -z, seen from the side
  3-ndc.png      clip space after the divide: the NDC cube, what clipping kept in the
                 objects' colours and what it cut away in red
  4-screen.png   screen space: the final image with every triangle's outline
  stages.json    every stage's vertex data: object, world, eye, clip (with outcodes),
                 clipped polygons (weights, planes), NDC, screen, fan pieces and culling

options:
  --width W, --height H    picture size (default: the scene's aspect ratio, fitted to 400x300)
  --samples N              samples per pixel (default: the scene's)
)" + std::string(kBackendOptionsUsage) + R"(  --scene N, --camera N|NAME   glTF: as for render
  --animation N|NAME|all, --time T   as for render: the pictures of the frame at time T
)" + std::string(kInputOptionsUsage) + R"(  --force                  replace files of the five names above even when DIR is not an
                           earlier stages output (without it, stages replaces them only when
                           DIR/stages.json is one it wrote; other files are never touched)
  -q, --quiet              print nothing on success

exit codes: 0 written, 2 bad input or usage (nothing written), or over a limit, 3 internal
error, 4 the OpenImageIO module is missing (README.md, "Exit codes")
)";

// Every file stages writes: its own files, the only ones it ever replaces.
const char* const kStagesFiles[] = {"1-world.png", "2-eye.png", "3-ndc.png", "4-screen.png", "stages.json"};

// Pictures small enough for golden tests and a glance, large enough for the legend.
constexpr int kDefaultMaxWidth = 400;
constexpr int kDefaultMaxHeight = 300;

struct StagesOptions {
    SceneArguments scene;
    std::string outputDir;
    BackendOptions backend;
    bool quiet = false;
    bool force = false;
};

StagesOptions parseStagesArguments(const Arguments& args) {
    StagesOptions o;
    ArgumentCursor cursor(args);
    while (!cursor.done()) {
        std::string word = cursor.next();
        if (cursor.takeSceneArgument(word, o.scene)) continue;
        if (word == "-o" || word == "--output") o.outputDir = cursor.valueFor(word);
        else if (parseBackendOption(word, cursor, o.backend)) continue;
        else if (word == "-q" || word == "--quiet") o.quiet = true;
        else if (word == "--force") o.force = true;
        else throw InputError("", word, "unknown option (see 'rasterpipe stages --help')");
    }
    if (o.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe stages --help')");
    if (o.outputDir.empty()) throw InputError("", "", "no output directory given: use -o DIR");
    return o;
}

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

}  // namespace

int runStages(const Arguments& args) {
    if (wantsHelp(args)) {
        std::cout << kStagesUsage;
        return kExitSuccess;
    }
    StagesOptions o = parseStagesArguments(args);
    std::filesystem::path dir = o.outputDir;

    MemoryBudget budget = makeMemoryBudget(o.scene.maxMemory);
    o.scene.gltf.input.memory = &budget;
    Scene scene = loadSceneFile(o.scene.path, o.scene.gltf, o.scene.animation);
    printSceneWarnings("stages", scene);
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

    ThreadLimit threadLimit(o.backend.threads);
    debug::StageRecorder recorder;
    RenderOptions options;
    options.observer = &recorder;
    options.backendKind = o.backend.backend;
    options.memory = &budget;
    RenderResult result = renderScene(scene, options);
    printRenderWarnings("stages", scene, result.counts);
    std::vector<debug::StagePicture> pictures = debug::makeStagePictures(scene, recorder.recording(), result.framebuffer);
    for (const debug::StagePicture& picture : pictures) {
        if (std::find(std::begin(kStagesFiles), std::end(kStagesFiles), picture.fileName) == std::end(kStagesFiles)) {
            throw std::logic_error("stages would write " + picture.fileName + ", which kStagesFiles does not list");
        }
    }
    // Only now, with everything to write in hand, is the folder created or checked.
    prepareOutputFolder(dir, o.force);
    for (const debug::StagePicture& picture : pictures) writeSrgb8Image(dir / picture.fileName, picture.image);
    writeTextFileAtomically(dir / "stages.json", debug::formatStageDataJson(recorder.recording(), o.scene.path));
    if (!o.quiet) {
        std::cout << "rasterpipe stages: wrote";
        for (const debug::StagePicture& picture : pictures) std::cout << " " << picture.fileName;
        std::cout << " and stages.json to " << o.outputDir << " (" << scene.width << "x" << scene.height << ")\n";
    }
    return kExitSuccess;
}

}  // namespace rasterpipe::cli
