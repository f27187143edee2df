// `rasterpipe bench SCENE [options]`: load a scene once, render it N times with one back end
// object, and print the frame times on one line that scripts parse (bench/compare-with-llvmpipe,
// docs/performance.md).
//
// Implements: the options, and what one frame is: one renderScene call, vertex stages to the
// last shaded fragment, its framebuffer's allocation and clear included (the loop and the
// line are frame_timing.hpp's, shared with the llvmpipe comparator).
// With --stats, the last timed frame's stage times and counts go to standard error (standard
// output stays the one line).
// Does not implement: resolving, encoding or writing the image (nothing leaves the process
// but the line and the statistics), or asserting anything about the times.
#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "shading_arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_statistics.hpp"
#include "frame_timing.hpp"
#include "scene_warnings.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kBenchFooter = R"(Loads SCENE (JSON, .gltf or .glb) once, renders one warm-up frame, then renders it N more
times and prints one line (keys in this order, space separated):

  frames=N ms_per_frame_median=X ms_per_frame_min=Y triangles=T pixels=WxH threads=T
  backend=B load_ms=L

A frame is one call of the whole pipeline, vertex stages to the last fragment, allocating
and clearing the framebuffer included; resolving, encoding and writing the image are not
part of it (nothing is written). triangles counts the triangles submitted per frame, threads
the threads allowed, load_ms the time to load the scene file (decoding textures and building
mipmaps included).

Examples:
  rasterpipe bench scenes/showcase.json --frames 20
  rasterpipe bench model.glb --width 1920 --height 1080 --threads 1 --backend reference

Exit codes: 0 measured, 2 bad input or usage, or over a limit, 3 internal error,
4 the OpenImageIO module is missing (README.md, "Exit codes"))";

struct BenchOptions {
    BenchArguments bench;
    BackendOptions backend;
    ShadingArguments shading;  // tone mapping is not part of a bench frame (no image is written)
    bool stats = false;
};

int runBench(const CLI::App& command, BenchOptions& o);

}  // namespace

CommandRunner defineBenchCommand(CLI::App& command) {
    auto o = std::make_shared<BenchOptions>();
    command.footer(kBenchFooter);
    addBenchOptions(command, o->bench);
    addShadingOptions(command, o->shading);
    addBackendOptions(command, o->backend);
    addFlag(command, "--stats",
            "after the line, on standard error: the last frame's time per\n"
            "stage and its counts, as render --stats prints them (resolve,\n"
            "encode and write are not part of a bench frame: 0); timing the\n"
            "stages reads the clock once per fragment batch (as --verbose)",
            o->stats)
        ->group("Output");
    return [&command, o] { return runBench(command, *o); };
}

namespace {


int runBench(const CLI::App& command, BenchOptions& o) {
    rejectExtraWords(command, "bench", "only one scene at a time");
    if (o.bench.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe bench --help')");
    o.stats = o.stats || verbose();

    auto loadStart = std::chrono::steady_clock::now();
    SceneArguments& s = o.bench.scene;
    MemoryBudget budget = makeMemoryBudget(s.maxMemory);
    s.gltf.input.memory = &budget;
    Scene scene = loadSceneFile(s.path, s.gltf, s.size, s.animation);
    double loadMs = millisecondsSince(loadStart);
    printSceneWarnings("bench", scene);

    ThreadLimit threadLimit(o.backend.threads);
    // One back end for every frame, as an application keeps its renderer between frames.
    std::unique_ptr<RasterBackend> backend = makeRasterBackend(o.backend.backend);
    RenderOptions renderOptions;
    renderOptions.backend = backend.get();
    renderOptions.hideSurfaces = o.backend.hideSurfaces;
    renderOptions.memory = &budget;
    applyShadingArguments(o.shading, scene, renderOptions);
    renderOptions.measureTimes = o.stats;

    std::uint64_t triangles = 0;
    bool first = true;
    BenchReport report;
    PipelineCounts lastCounts;  // of the last frame, for --stats (the framebuffer is not kept)
    FrontEndTimes lastTimes;
    report.frameMs = timeFrames(o.bench.frames, [&] {
        RenderResult result = renderScene(scene, renderOptions);
        // Every frame draws the same scene: a different count would mean that the loop
        // measures something other than it says.
        if (first) {
            triangles = result.counts.trianglesSubmitted;
            printRenderWarnings("bench", scene, result.counts);
        }
        else if (result.counts.trianglesSubmitted != triangles) throw std::logic_error("frames submitted different triangle counts");
        first = false;
        lastCounts = result.counts;
        lastTimes = result.times;
    });
    report.triangles = triangles;
    report.width = scene.width;
    report.height = scene.height;
    report.threads = threadLimit.threads();
    report.backend = rasterBackendName(o.backend.backend);
    report.loadMs = loadMs;
    std::cout << formatBenchReport(report) << std::flush;
    if (o.stats) printFrameStatistics(std::cerr, lastCounts, lastTimes, OutputTimes{});
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
