// `rasterpipe animate SCENE -o frames/%04d.png`: an animation rendered frame by frame into a
// PNG sequence (or one animated GIF), each frame written atomically, on one machine or
// spread over a scheduler's tasks (animation/frame_plan.hpp, docs/distributed.md).
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <memory>
#include <iostream>
#include <optional>
#include <string>

#include <rasterpipe/animation/frame_plan.hpp>
#include <rasterpipe/image/png_output.hpp>
#include <rasterpipe/image/tone_mapping.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/io/stop_request.hpp>
#include <rasterpipe/oiio/oiio_module.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "camera_arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "scene_warnings.hpp"
#include "shading_arguments.hpp"
#include "frame_timing.hpp"
#include "output_template.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kAnimateFooter = R"(Renders the scene's animation (glTF animations, JSON scene tracks) frame by frame; frame f
is the scene at time f / fps, exactly what 'rasterpipe render --time f/fps' writes with the
same options. Every frame is written atomically: an interrupted run leaves only complete
frames, and --skip-existing resumes it.

Progress: a bar on a terminal (stderr), one line per frame otherwise.
SIGINT/SIGTERM: the frame in flight is finished, then the command stops with 130/143.

Examples:
  rasterpipe animate scenes/animation/flythrough.json -o frames/%04d.png --fps 30
  rasterpipe animate model.glb -o turn.gif --frames 0:47 --width 320
  rasterpipe animate model.glb -o frames/%04d.png --shard 2/8 --skip-existing

Exit codes: 0 every frame of the shard written, 2 bad input, 3 internal error,
130/143 stopped by SIGINT/SIGTERM (every frame written so far is complete))";


struct AnimateOptions {
    SceneArguments scene;
    CameraArguments camera;
    BackendOptions backend;
    ShadingArguments shading;
    std::string output;
    double fps = 24;
    std::optional<FrameRange> frames;
    std::optional<double> duration;
    std::optional<Shard> shard;
    std::optional<long> shards;
    bool skipExisting = false;
};

// One line per frame when stderr is not a terminal (a log, CI, a scheduler's output file);
// a bar redrawn in place when it is.
class Progress {
public:
    Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1) {}

    void frameDone(long frame, const std::string& file, bool skipped) {
        ++done_;
        if (quiet_) return;
        if (!terminal_) {
            std::cerr << "rasterpipe animate: frame " << frame << " (" << done_ << "/" << total_ << ") "
                      << (skipped ? "exists, skipped: " : "written: ") << file << "\n";
            return;
        }
        constexpr int kBarWidth = 40;
        int filled = static_cast<int>(kBarWidth * done_ / std::max<std::size_t>(total_, 1));
        std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(kBarWidth - filled), '.')
                  << "] " << done_ << "/" << total_ << " frames" << std::flush;
        if (done_ == total_) std::cerr << "\n";
    }

    std::size_t done() const { return done_; }

private:
    std::size_t total_, done_ = 0;
    bool quiet_, terminal_;
};

int runAnimate(const CLI::App& command, AnimateOptions& o);

}  // namespace

CommandRunner defineAnimateCommand(CLI::App& command) {
    auto o = std::make_shared<AnimateOptions>();
    command.footer(kAnimateFooter);
    addValueOption(command, "-o,--output", "PATTERN",
                   "frame file names with one %d or %0Nd (frames/%04d.png), or {frame}\n"
                   "or {frame:0N} (frames/{model}-{frame:04}.png; README, \"Output\n"
                   "names\"); the directory must exist. Or one .gif file: an animated\n"
                   "GIF, looping, written through OpenImageIO when every frame is rendered",
                   o->output);
    addValueOption(command, "--fps", "F", "frames per second (default 24, at most 1000)",
                   [o](const std::string& option, const std::string& text) {
                       o->fps = parseFramesPerSecond(option, text);
                   })
        ->group("Frames");
    addValueOption(command, "--frames", "A:B", "render frames A to B, inclusive",
                   [o](const std::string&, const std::string& text) { o->frames = parseFrameRange(text); })
        ->group("Frames");
    addValueOption(command, "--duration", "S",
                   "render frames 0 .. round(S * fps) - 1 (default: up to the last\n"
                   "key, frame floor(end * fps))",
                   [o](const std::string& option, const std::string& text) { o->duration = parseDouble(option, text); })
        ->group("Frames");
    addValueOption(command, "--shard", "I/N",
                   "render only the frames f with f mod N = I (0 <= I < N); without it\n"
                   "the shard comes from SLURM_ARRAY_TASK_ID (a Slurm job array) or\n"
                   "JOB_COMPLETION_INDEX (a Kubernetes indexed job, with --shards N)",
                   [o](const std::string&, const std::string& text) { o->shard = parseShard(text); })
        ->group("Frames");
    addValueOption(command, "--shards", "N", "the number of shards when the environment gives only the index",
                   [o](const std::string& option, const std::string& text) { o->shards = parsePositiveInt(option, text); })
        ->group("Frames");
    addFlag(command, "--skip-existing", "leave frames whose file already exists (resume a pre-empted run)", o->skipExisting)
        ->group("Frames");
    addSceneOptions(command, o->scene);
    addCameraOptions(command, o->camera);
    addShadingOptions(command, o->shading);
    addBackendOptions(command, o->backend);
    return [&command, o] { return runAnimate(command, *o); };
}

namespace {

int runAnimate(const CLI::App& command, AnimateOptions& o) {
    rejectExtraWords(command, "animate", "only one scene at a time");
    if (o.scene.animation.time) throw InputError("", "--time", "animate renders many times: use --frames, --duration and --fps");
    if (o.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe animate --help')");
    if (o.output.empty()) throw InputError("", "", "no output given: use -o frames/%04d.png");
    if (o.frames && o.duration) throw InputError("", "--duration", "give --frames or --duration, not both");
    if (o.shard && o.shards) throw InputError("", "--shards", "is for an index from the environment; --shard I/N says both");
    // {model}, {camera} and {frame:0N} (output_template.hpp): a template with {frame} becomes
    // the %0Nd pattern below.
    const bool frameTemplate = hasFramePlaceholder(o.output);
    const OutputTemplateValues names = outputTemplateValues(o.scene.path, o.scene.gltf.camera);
    o.output = frameTemplate ? framePatternFromTemplate(o.output, names) : expandOutputTemplate(o.output, names);
    // One animated GIF (through the OpenImageIO module), or a sequence of PNG frames.
    const bool gif = hasExtension(o.output, {".gif"});
    if (gif && frameTemplate) throw InputError("", "-o", "a GIF is one file: {frame} is for PNG frames");
    std::optional<FramePattern> pattern;
    if (gif) {
        if (o.shard || o.shards || o.skipExisting) throw InputError(o.output, "", "a GIF is one file: --shard, --shards and --skip-existing are for frame sequences");
    } else {
        pattern.emplace(o.output);
        if (!hasExtension(pattern->fileFor(0), {".png"})) throw InputError(o.output, "", "frames are written as .png files (or give one .gif)");
    }
    std::filesystem::path directory = std::filesystem::path(gif ? o.output : pattern->fileFor(0)).parent_path();
    if (!directory.empty() && !std::filesystem::is_directory(directory)) throw InputError(o.output, "", "the output directory does not exist");

    MemoryBudget budget = makeMemoryBudget(o.scene.maxMemory);
    o.scene.gltf.input.memory = &budget;
    Scene scene = loadSceneFile(o.scene.path, o.scene.gltf, o.scene.size, o.scene.animation);
    printSceneWarnings("animate", scene);
    // Worked out once on the scene as loaded, applied to every frame's pose (camera_arguments.hpp).
    const CameraSetup cameraSetup(o.camera, scene);
    const double end = scene.animation ? scene.animation->endTime() : 0.0;
    FrameRange range = o.frames ? *o.frames : o.duration ? frameRangeForDuration(*o.duration, o.fps) : defaultFrameRange(end, o.fps);
    Shard shard;
    if (o.shard) shard = *o.shard;
    else if (gif) {
    } else if (auto fromEnvironment = shardFromEnvironment([](const char* name) { return std::getenv(name); }, o.shards)) shard = *fromEnvironment;
    else if (o.shards) throw InputError("", "--shards", "no shard index in the environment (JOB_COMPLETION_INDEX, SLURM_ARRAY_TASK_ID): use --shard I/N");
    std::vector<long> frames = framesOfShard(range, shard);
    if (!quiet()) {
        std::cerr << "rasterpipe animate: " << frames.size() << " of frames " << range.first << ".." << range.last << " at " << o.fps
                  << " fps" << (shard.source.empty() ? "" : ", shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + " (" + shard.source + ")")
                  << "\n";
    }

    ThreadLimit threadLimit(o.backend.threads);
    RenderOptions renderOptions;
    renderOptions.backendKind = o.backend.backend;
    renderOptions.memory = &budget;
    applyShadingArguments(o.shading, scene, renderOptions);
    Progress progress(frames.size(), quiet());
    // GIF has one bit of alpha at most: its frames are opaque.
    const bool withAlpha = !gif && scene.background.w < 1.0f;
    std::vector<Srgb8Image> gifFrames;
    // Ctrl-C or SIGTERM (a scheduler pre-empting the task): finish the frame in flight, write
    // no more, exit 128 + signal; --skip-existing resumes (io/stop_request.hpp).
    installStopRequestHandlers();
    for (long frame : frames) {
        if (int signal = stopRequested()) {
            std::cerr << "\nrasterpipe animate: stopped by signal " << signal << " after " << progress.done() << " of "
                      << frames.size() << " frames" << (gif ? " (no GIF written)" : "; --skip-existing resumes") << "\n";
            return 128 + signal;
        }
        const std::string file = gif ? o.output : pattern->fileFor(frame);
        if (o.skipExisting && std::filesystem::exists(file)) {
            progress.frameDone(frame, file, true);
            continue;
        }
        Scene posed = scene;
        if (posed.animation) posed.animation->pose(posed, static_cast<double>(frame) / o.fps);
        cameraSetup.apply(posed);
        auto frameStart = std::chrono::steady_clock::now();
        RenderResult result = renderScene(posed, renderOptions);
        if (verbose()) std::cerr << "rasterpipe animate: frame " << frame << " rendered in " << millisecondsSince(frameStart) << " ms\n";
        if (frame == frames.front()) printRenderWarnings("animate", posed, result.counts);
        LinearImage resolved = result.framebuffer.resolve();
        toneMapImage(resolved, o.shading.toneMapping, o.shading.exposureEv);
        Srgb8Image image = encodeToSrgb8(resolved, withAlpha);
        if (gif) {
            gifFrames.push_back(std::move(image));
        } else {
            writeSrgb8Image(file, image);
        }
        progress.frameDone(frame, gif ? "(" + o.output + ")" : file, false);
    }
    if (gif) oiioModule("to write animated GIF files").writeSrgb8Animation(o.output, gifFrames, o.fps);
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
