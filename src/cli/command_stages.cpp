// `rasterpipe stages SCENE -o DIR`: one picture per space of the pipeline, with a legend,
// and a JSON file of every stage's vertex data (debug/stage_pictures.hpp,
// debug/stage_recorder.hpp; docs/debugging.md shows them).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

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

namespace rasterpipe::cli {

namespace {

const std::string kStagesUsage = R"(usage: rasterpipe stages SCENE -o DIR [options]

Renders SCENE and writes into DIR (which must exist):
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
  -q, --quiet              print nothing on success

exit codes: 0 written, 2 bad input, 3 internal error
)";

// Pictures small enough for golden tests and a glance, large enough for the legend.
constexpr int kDefaultMaxWidth = 400;
constexpr int kDefaultMaxHeight = 300;

struct StagesOptions {
    SceneArguments scene;
    std::string outputDir;
    BackendOptions backend;
    bool quiet = false;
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
        else throw InputError("", word, "unknown option (see 'rasterpipe stages --help')");
    }
    if (o.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe stages --help')");
    if (o.outputDir.empty()) throw InputError("", "", "no output directory given: use -o DIR");
    return o;
}

}  // namespace

int runStages(const Arguments& args) {
    if (wantsHelp(args)) {
        std::cout << kStagesUsage;
        return kExitSuccess;
    }
    StagesOptions o = parseStagesArguments(args);
    std::filesystem::path dir = o.outputDir;
    if (!std::filesystem::is_directory(dir)) throw InputError(o.outputDir, "", "the output directory does not exist");

    Scene scene = loadSceneFile(o.scene.path, o.scene.gltf);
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
    RenderResult result = renderScene(scene, options);
    std::vector<debug::StagePicture> pictures = debug::makeStagePictures(scene, recorder.recording(), result.framebuffer);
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
