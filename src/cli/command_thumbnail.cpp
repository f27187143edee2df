// `rasterpipe thumbnail INPUT OUTPUT --size S`: the freedesktop thumbnailer's contract
// (Thumbnail Managing Standard 0.9.0, "Thumbnailers": a command with %i the input, %o the
// output, %s the size), as packaging/rasterpipe.thumbnailer names it:
// `Exec=rasterpipe thumbnail %i %o --size %s`. A square PNG of S×S pixels, the model framed
// automatically from a three-quarter view on a transparent background (framed_view.hpp).
//
// OUTPUT is always a PNG, whatever its name ends with: file managers choose it. `-` writes it to
// standard output. Does not implement: the thumbnail cache's naming and its tEXt Thumb::URI
// keys (the file manager writes the cache entry from our PNG), bulk (command_thumbnails.cpp).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <rasterpipe/image/png_writer.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "framed_view.hpp"
#include "frame_timing.hpp"
#include "scene_warnings.hpp"
#include "standard_output.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kThumbnailFooter = R"(The desktop thumbnailer (packaging/rasterpipe.thumbnailer, installed in
share/thumbnailers/): Exec=rasterpipe thumbnail %i %o --size %s. OUTPUT is a square PNG of
SxS pixels whatever its name, '-' for standard output; the model is seen from a three-quarter
view (front turned 30 degrees about +Y, raised 20), framed with a 5% margin, lit as render
lights it by default, on a transparent background.

Examples:
  rasterpipe thumbnail model.glb model.png --size 256
  rasterpipe thumbnail scenes/gltf/blender_like.glb - --size 128 > thumb.png

Exit codes: 0 written, 2 bad input (nothing written), 3 internal error)";

// The freedesktop cache's "large" size, the usual request.
constexpr int kDefaultThumbnailSize = 256;

struct ThumbnailOptions {
    std::string input, output;
    int size = kDefaultThumbnailSize;
    GltfLoadOptions gltf;
    std::optional<std::uint64_t> maxMemory;
    BackendOptions backend;
};

int runThumbnail(const CLI::App& command, ThumbnailOptions& o);

}  // namespace

CommandRunner defineThumbnailCommand(CLI::App& command) {
    auto o = std::make_shared<ThumbnailOptions>();
    command.footer(kThumbnailFooter);
    addValueOption(command, "INPUT", "", "a glTF 2.0 file (.gltf, .glb) or a JSON scene (.json)", o->input);
    addValueOption(command, "OUTPUT", "", "the PNG to write (atomically), or - for standard output", o->output);
    addValueOption(command, "-s,--size", "S",
                   "the thumbnail's width and height in pixels (default 256; 1.." + std::to_string(kMaxImageDimension) + ")",
                   [o](const std::string& option, const std::string& text) { o->size = parseImageDimension(option, text); });
    addInputOptions(command, o->gltf.input, o->maxMemory);
    addBackendOptions(command, o->backend);
    return [&command, o] { return runThumbnail(command, *o); };
}

namespace {

int runThumbnail(const CLI::App& command, ThumbnailOptions& o) {
    rejectExtraWords(command, "thumbnail", "expected INPUT OUTPUT");
    if (o.input.empty() || o.output.empty()) throw InputError("", "", "expected INPUT OUTPUT (see 'rasterpipe thumbnail --help')");
    const bool toStandardOutput = o.output == kStandardOutputName;
    if (toStandardOutput) requirePipedStandardOutput("OUTPUT");
    const std::filesystem::path output = o.output;
    if (!toStandardOutput && !output.parent_path().empty() && !std::filesystem::is_directory(output.parent_path())) {
        throw InputError(o.output, "", "the output directory does not exist");
    }
    auto start = std::chrono::steady_clock::now();
    MemoryBudget budget = makeMemoryBudget(o.maxMemory);
    o.gltf.input.memory = &budget;
    ImageSizeOverride size;
    size.width = size.height = o.size;
    size.samples = kFramedViewSamples;
    Scene scene = loadSceneFile(o.input, o.gltf, size);
    printSceneWarnings("thumbnail", scene);
    applyCameraControls(scene, framedViewControls());
    scene.background = kTransparentBackground;
    scene.environmentBackground = false;

    ThreadLimit threadLimit(o.backend.threads);
    RenderOptions renderOptions;
    renderOptions.backendKind = o.backend.backend;
    renderOptions.hideSurfaces = o.backend.hideSurfaces;
    renderOptions.memory = &budget;
    ShadingArguments shading;  // render's defaults
    applyShadingArguments(shading, scene, renderOptions);
    Srgb8Image image = renderToSrgb8(scene, renderOptions, shading, true, "thumbnail");
    if (toStandardOutput) writeSrgb8PngToStandardOutput(image);
    else writeSrgb8Png(output, image);
    if (verbose()) {
        std::cerr << "rasterpipe thumbnail: " << o.input << " -> " << o.output << " (" << o.size << "x" << o.size << ", "
                  << millisecondsSince(start) << " ms)\n";
    }
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
