// `rasterpipe turntable MODEL -o out.gif --frames 36`: the camera orbits the framed model
// (framed_view.hpp, turntableCameras): frame k looks from azimuth k·360/frames about +Y,
// raised --elevation degrees, every frame at the same distance; written as one looping
// animated GIF the way `rasterpipe animate` writes one (OiioModule::writeSrgb8Animation, in
// the OpenImageIO module), or as PNG frames when -o holds a frame placeholder.
//
// Does not implement: playing the model's own animation while it turns (animate does that
// with a fixed camera), camera controls other than --elevation.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/image/color.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/stop_request.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "framed_view.hpp"
#include "frame_timing.hpp"
#include "output_template.hpp"
#include "scene_warnings.hpp"
#include "shading_arguments.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kTurntableFooter = R"(The camera orbits the model: frame k looks from azimuth k*360/FRAMES degrees about +Y,
raised --elevation degrees (default 20), at one distance for every frame (the largest that
automatic framing, with its 5% margin, asks for at any of the angles). The scene's own
camera is not used. A .gif output is one looping animated GIF (opaque: GIF has no partial
alpha), written when every frame is rendered.

Examples:
  rasterpipe turntable model.glb -o turn.gif --frames 36
  rasterpipe turntable model.glb -o turn.gif --frames 72 --size 320 --fps 24 --elevation 30
  rasterpipe turntable model.glb -o 'turn/{model}-{frame:03}.png' --frames 24

Exit codes: 0 written, 2 bad input (nothing written), 3 internal error, 4 the OpenImageIO
module is missing (GIF is written through it), 130/143 stopped by SIGINT/SIGTERM)";

constexpr int kDefaultTurntableFrames = 36;
constexpr int kMaxTurntableFrames = 3600;  // a tenth of a degree per frame; more is a typo
constexpr int kDefaultTurntableSize = 256;
constexpr double kDefaultTurntableFps = 12;  // 36 frames: one turn in 3 s

struct TurntableOptions {
    SceneArguments scene;
    BackendOptions backend;
    ShadingArguments shading;
    std::string output;
    int frames = kDefaultTurntableFrames;
    int size = kDefaultTurntableSize;
    double fps = kDefaultTurntableFps;
    double elevationDegrees = kFramedViewElevationDegrees;
    std::optional<Vec4f> background;
};

int runTurntable(const CLI::App& command, TurntableOptions& o);

}  // namespace

CommandRunner defineTurntableCommand(CLI::App& command) {
    auto o = std::make_shared<TurntableOptions>();
    command.footer(kTurntableFooter);
    addValueOption(command, "-o,--output", "OUT.gif",
                   "the animated GIF to write (atomically), or PNG frames when the name\n"
                   "holds {frame} or {frame:0N} (turn/{model}-{frame:03}.png); also\n"
                   "{model} and {camera} (README, \"Output names\")",
                   o->output);
    addValueOption(command, "--frames", "N", "frames in one turn (default 36: 10 degrees apart; at most 3600)",
                   [o](const std::string& option, const std::string& text) {
                       o->frames = parsePositiveInt(option, text);
                       if (o->frames > kMaxTurntableFrames) throw InputError("", option, "must be at most 3600, got " + text);
                   })
        ->group("Frames");
    addValueOption(command, "--fps", "F", "frames per second of the GIF (default 12, at most 1000)",
                   [o](const std::string& option, const std::string& text) {
                       o->fps = parseFramesPerSecond(option, text);
                   })
        ->group("Frames");
    addValueOption(command, "--elevation", "DEG", "how far the camera is raised above the model's equator (default 20)",
                   [o](const std::string& option, const std::string& text) {
                       o->elevationDegrees = parseDouble(option, text);
                       if (!(o->elevationDegrees > -90 && o->elevationDegrees < 90)) {
                           throw InputError("", option, "must be more than -90 and less than 90 degrees");
                       }
                   })
        ->group("Frames");
    addValueOption(command, "-s,--size", "S",
                   "width and height of the frames unless --width/--height say\n"
                   "otherwise (default 256)",
                   [o](const std::string& option, const std::string& text) { o->size = parseImageDimension(option, text); })
        ->group(kSceneGroup);
    addValueOption(command, "--background", "COLOR", "#RRGGBB (sRGB); default the scene's",
                   [o](const std::string& option, const std::string& text) {
                       o->background = parseHexColor(text);
                       if (!o->background) throw InputError("", option, "expected #RRGGBB, got '" + text + "'");
                   });
    addSceneOptions(command, o->scene);
    addShadingOptions(command, o->shading);
    addBackendOptions(command, o->backend);
    return [&command, o] { return runTurntable(command, *o); };
}

namespace {

int runTurntable(const CLI::App& command, TurntableOptions& o) {
    rejectExtraWords(command, "turntable", "only one model at a time");
    if (o.scene.path.empty()) throw InputError("", "", "no model given (see 'rasterpipe turntable --help')");
    if (o.output.empty()) throw InputError("", "", "no output given: use -o OUT.gif");
    // One GIF, or PNG frames when the name holds {frame} (output_template.hpp).
    const OutputTemplateValues names = outputTemplateValues(o.scene.path, o.scene.gltf.camera);
    const bool pngFrames = hasFramePlaceholder(o.output);
    const std::string gifName = pngFrames ? "" : expandOutputTemplate(o.output, names);
    const std::string firstName = pngFrames ? expandOutputTemplate(o.output, names, 0) : gifName;
    if (pngFrames && !hasExtension(firstName, {".png"})) throw InputError(o.output, "", "frames are written as .png files (or give one .gif)");
    if (!pngFrames && !hasExtension(gifName, {".gif"})) throw InputError(o.output, "", "the output must be a .gif file (or PNG frames named with {frame:04})");
    const std::filesystem::path directory = std::filesystem::path(firstName).parent_path();
    if (!directory.empty() && !std::filesystem::is_directory(directory)) throw InputError(o.output, "", "the output directory does not exist");

    MemoryBudget budget = makeMemoryBudget(o.scene.maxMemory);
    o.scene.gltf.input.memory = &budget;
    ImageSizeOverride size = o.scene.size;
    if (!size.width && !size.height) size.width = size.height = o.size;
    else if (!size.width) size.width = o.size;
    else if (!size.height) size.height = o.size;
    if (!size.samples) size.samples = kFramedViewSamples;
    Scene scene = loadSceneFile(o.scene.path, o.scene.gltf, size, o.scene.animation);
    printSceneWarnings("turntable", scene);
    if (o.background) scene.background = srgbToLinear(*o.background);
    if (!pngFrames) scene.background.w = 1;  // GIF: opaque frames
    const std::vector<Camera> cameras = turntableCameras(scene, o.frames, o.elevationDegrees);

    ThreadLimit threadLimit(o.backend.threads);
    RenderOptions renderOptions;
    renderOptions.backendKind = o.backend.backend;
    renderOptions.hideSurfaces = o.backend.hideSurfaces;
    renderOptions.memory = &budget;
    applyShadingArguments(o.shading, scene, renderOptions);
    installStopRequestHandlers();
    std::vector<Srgb8Image> frames;
    const bool terminal = isatty(STDERR_FILENO) == 1;
    for (int k = 0; k < o.frames; ++k) {
        if (int signal = stopRequested()) {
            std::cerr << "\nrasterpipe turntable: stopped by signal " << signal << " after " << k << " of " << o.frames
                      << " frames (no GIF written)\n";
            return 128 + signal;
        }
        Scene view = scene;
        view.camera = cameras[static_cast<std::size_t>(k)];
        Srgb8Image image = renderToSrgb8(view, renderOptions, o.shading, pngFrames && scene.background.w < 1.0f, k == 0 ? "turntable" : "");
        if (pngFrames) writeSrgb8Image(expandOutputTemplate(o.output, names, k), image);
        else frames.push_back(std::move(image));
        if (!quiet() && terminal) std::cerr << "\rrasterpipe turntable: " << k + 1 << "/" << o.frames << " frames" << std::flush;
    }
    if (!quiet() && terminal) std::cerr << "\n";
    if (!pngFrames) oiioModule("to write animated GIF files").writeSrgb8Animation(gifName, frames, o.fps);
    if (!quiet()) {
        std::cout << "rasterpipe turntable: wrote " << (pngFrames ? o.output : gifName) << " (" << o.frames << " frames of " << scene.width << "x"
                  << scene.height << ", " << 360.0 / o.frames << " degrees apart)\n";
    }
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
