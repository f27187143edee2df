// llvmpipe_bench: times Mesa's llvmpipe (OpenGL ES 3, EGL surfaceless) on a scene with the
// frame loop of `rasterpipe bench` and prints the same line, with backend=llvmpipe, so that
// bench/compare-with-llvmpipe can put the two side by side.
//
//   llvmpipe_bench SCENE [--width W --height H] [--frames N] [--threads T] [--samples S]
//                  [--color-format srgb8|rgba8|float] [-o LAST_FRAME.png] [--scene N] [--camera C]
//
// Implements: loading the scene as rasterpipe does (load_ms is that), uploading it once
// (gl_reference/gles_scene_renderer.hpp: eye-space vertices, indices, our mip chain), then per
// frame: clear, every draw call, glFinish — the frame's pixels are all written when it returns.
// Threads: LP_NUM_THREADS = T is set before the context exists (llvmpipe reads it once);
// without --threads, llvmpipe's default of one rasterizer thread per core, reported as the
// core count. llvmpipe's calling thread sets up and bins triangles besides those threads.
// Does not implement: lit materials (drawn unlit, as the benchmark scenes are), reading back a
// multisampled frame.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <GLES3/gl3.h>

#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "frame_timing.hpp"
#include "gles_context.hpp"
#include "gles_scene_renderer.hpp"

namespace {

using namespace rasterpipe;

constexpr const char* kUsage = R"(usage: llvmpipe_bench SCENE [options]

Times Mesa's llvmpipe drawing SCENE (JSON, .gltf or .glb, every material unlit) with the frame
loop of 'rasterpipe bench': one warm-up frame, then N frames of clear + draw calls + glFinish.
Prints the line 'rasterpipe bench' prints, with backend=llvmpipe.

options:
  --width W, --height H    image size, as for rasterpipe (default: the scene's)
  --samples N              samples per pixel (llvmpipe: 1 or 4)
  --frames N               frames timed after the warm-up frame (default 10)
  --threads N              llvmpipe's rasterizer threads (LP_NUM_THREADS; default: one per core)
  --color-format rgba8|srgb8|float
                           the colour buffer: rgba8 (default) stores the shaded (linear) values
                           as they are, what most GL programs draw into and the fastest for
                           llvmpipe; srgb8 SRGB8_ALPHA8, sRGB-encoded as rasterpipe's PNG holds
                           them; float RGBA32F, as the differential tests draw. Textures are
                           SRGB8_ALPHA8 for the 8-bit formats, RGBA32F for float
  -o, --output FILE.png    write the last frame (single-sampled only)
  --scene N, --camera N|NAME   glTF: as for rasterpipe

exit codes: 0 measured, 2 bad input, 3 no llvmpipe (or an OpenGL ES error)
)";

struct Options {
    cli::BenchArguments bench;
    std::optional<int> threads;  // LP_NUM_THREADS; absent: llvmpipe's default
    std::optional<std::string> outputPath;
    gl_reference::ColorFormat format = gl_reference::ColorFormat::Rgba8;
};

// The options, declared with the CLI's shared helpers (src/cli/arguments.hpp) so that the
// scene's words read and fail the same way as rasterpipe bench's.
void defineOptions(CLI::App& app, Options& o) {
    app.allow_extras();
    cli::addBenchOptions(app, o.bench);
    cli::addThreadsOption(app, "llvmpipe's rasterizer threads (LP_NUM_THREADS; default: one per core)",
                          [&o](int threads) { o.threads = threads; });
    cli::addChoiceOption<gl_reference::ColorFormat>(app, "--color-format", "the colour buffer",
                                                    {{"srgb8", gl_reference::ColorFormat::Srgb8},
                                                     {"rgba8", gl_reference::ColorFormat::Rgba8},
                                                     {"float", gl_reference::ColorFormat::Float}},
                                                    [&o](gl_reference::ColorFormat format) { o.format = format; });
    cli::addValueOption(app, "-o,--output", "FILE.png", "write the last frame (single-sampled only)", o.outputPath);
}

Options parseArguments(const std::vector<std::string>& args) {
    Options o;
    CLI::App app("llvmpipe_bench", "llvmpipe_bench");
    defineOptions(app, o);
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(std::move(reversed));
    } catch (const CLI::ParseError& error) {
        throw InputError("", "", std::string(error.what()) + " (see 'llvmpipe_bench --help')");
    }
    for (const std::string& word : app.remaining()) {
        throw InputError("", word, word[0] == '-' ? "unknown option (see 'llvmpipe_bench --help')" : "unexpected argument");
    }
    if (o.bench.scene.path.empty()) throw InputError("", "", "no scene given (see 'llvmpipe_bench --help')");
    return o;
}

int run(const std::vector<std::string>& args) {
    if (std::find(args.begin(), args.end(), "--help") != args.end() || std::find(args.begin(), args.end(), "-h") != args.end()) {
        std::cout << kUsage;
        return 0;
    }
    Options o = parseArguments(args);
    const cli::SceneArguments& s = o.bench.scene;
    if (o.outputPath && s.size.samples.value_or(1) != 1) {
        throw InputError("", "--output", "only a single-sampled frame can be written");
    }
    auto loadStart = std::chrono::steady_clock::now();
    Scene scene = loadSceneFile(s.path, s.gltf, s.size);
    double loadMs = cli::millisecondsSince(loadStart);

    gl_reference::GlesContext context(o.threads);
    std::cerr << "llvmpipe_bench: GL_RENDERER = " << context.renderer() << "\n";
    gl_reference::SceneRenderer renderer(scene, scene.width, scene.height, o.format, scene.samples);

    cli::BenchReport report;
    report.frameMs = cli::timeFrames(o.bench.frames, [&] {
        renderer.drawFrame();
        glFinish();
    });
    report.triangles = renderer.trianglesPerFrame();
    report.width = scene.width;
    report.height = scene.height;
    const char* environment = std::getenv("LP_NUM_THREADS");
    report.threads = o.threads ? *o.threads
                     : environment ? std::atoi(environment)
                                   : static_cast<int>(std::thread::hardware_concurrency());
    report.backend = "llvmpipe";
    report.loadMs = loadMs;
    if (GLenum error = glGetError(); error != GL_NO_ERROR) {
        throw gl_reference::GlesError("OpenGL ES error " + std::to_string(error) + " while drawing");
    }
    if (o.outputPath) writeSrgb8Image(*o.outputPath, encodeToSrgb8(renderer.readImage(), scene.background.w < 1.0f));
    std::cout << cli::formatBenchReport(report);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return run(args);
    } catch (const InputError& error) {
        std::cerr << "llvmpipe_bench: " << error.what() << "\n";
        return 2;
    } catch (const gl_reference::GlesError& error) {
        std::cerr << "llvmpipe_bench: " << error.what() << "\n";
        return 3;
    }
}
