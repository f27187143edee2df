// `rasterpipe trace SCENE --pixel X,Y | --triangle MESH:PRIMITIVE:INDEX [--json]`: follow
// one pixel or one triangle through every pipeline stage of a real render
// (debug/pipeline_tracer.hpp; docs/debugging.md explains the report).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <rasterpipe/debug/pipeline_tracer.hpp>
#include <rasterpipe/debug/trace_format.hpp>
#include <rasterpipe/debug/trace_target.hpp>
#include <rasterpipe/io/atomic_output.hpp>
#include <rasterpipe/io/input_error.hpp>
#include <rasterpipe/parallel/thread_limit.hpp>
#include <rasterpipe/pipeline/render.hpp>
#include <rasterpipe/pipeline/render_memory.hpp>
#include <rasterpipe/raster/fixed_point.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>

#include <rasterpipe/scene/scene_file.hpp>

#include "arguments.hpp"
#include "shading_arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_timing.hpp"
#include "scene_warnings.hpp"
#include "verbosity.hpp"

namespace rasterpipe::cli {

namespace {

constexpr const char* kTraceFooter = R"(Renders SCENE exactly as `rasterpipe render` does and reports what every stage did: for
--pixel, every triangle that reached the pixel: object -> world -> eye -> clip coordinates
with outcodes, the clipped polygon (planes that cut it, new vertices and their weights), NDC,
screen, edge functions and barycentrics at the pixel, depth against the stored depth, shader
input and output, and the final pixel value (before tone mapping: linear, sRGB-encoded,
clamped); for --triangle, one triangle through every stage, the pixels it covered and how
many survived the depth test. The tracer steps through the reference back end, and checks
that the --backend one renders the same frame, bit for bit (said on stderr).

Examples:
  rasterpipe trace scenes/debug/two-triangles.json --pixel 320,240
  rasterpipe trace model.glb --triangle 0:0:12 --json -o triangle.json

Exit codes: 0 traced, 2 bad input or usage (a pixel outside the image, no such triangle), or
over a limit, 3 internal error (and when the back ends disagree), 4 the OpenImageIO module is
missing (README.md, "Exit codes"))";

struct TraceOptions {
    SceneArguments scene;
    std::optional<std::string> pixel, triangle;
    std::optional<std::string> output;
    TextureLodRule textureLod = kDefaultTextureLodRule;
    BackendOptions backend;
    ShadingArguments shading;
    bool json = false;
};

int runTrace(const CLI::App& command, TraceOptions& o);

}  // namespace

CommandRunner defineTraceCommand(CLI::App& command) {
    auto o = std::make_shared<TraceOptions>();
    command.footer(kTraceFooter);
    addValueOption(command, "--pixel", "X,Y", "every triangle that reached pixel (X, Y) (0,0 is the top-left pixel)", o->pixel)
        ->group("What to trace (one of)");
    addValueOption(command, "--triangle", "MESH:PRIMITIVE:INDEX",
                   "one triangle through every stage. MESH is an instance name or index\n"
                   "(the order of \"objects\" in a JSON scene); PRIMITIVE the glTF primitive\n"
                   "of that mesh (0 for a JSON object); INDEX the triangle in it",
                   o->triangle)
        ->group("What to trace (one of)");
    addFlag(command, "--json", "print JSON instead of the report (numbers with 9 significant digits)", o->json)->group("Output");
    addValueOption(command, "-o,--output", "FILE", "write the report to FILE (atomically) instead of standard output", o->output)
        ->group("Output");
    addSceneOptions(command, o->scene);
    addTextureLodOption(command, o->textureLod);
    addShadingOptions(command, o->shading);
    addBackendOptions(command, o->backend);
    return [&command, o] { return runTrace(command, *o); };
}

namespace {


int runTrace(const CLI::App& command, TraceOptions& o) {
    rejectExtraWords(command, "trace", "only one scene at a time");
    if (o.scene.path.empty()) throw InputError("", "", "no scene given (see 'rasterpipe trace --help')");
    if (o.pixel.has_value() == o.triangle.has_value()) {
        throw InputError("", "", "give exactly one of --pixel X,Y and --triangle MESH:PRIMITIVE:INDEX");
    }
    if (o.output) {
        std::filesystem::path out = *o.output;
        if (!out.parent_path().empty() && !std::filesystem::is_directory(out.parent_path())) {
            throw InputError(*o.output, "", "the output directory does not exist");
        }
    }
    // The same size rules as `rasterpipe render`, so a trace describes the same image.
    MemoryBudget budget = makeMemoryBudget(o.scene.maxMemory);
    o.scene.gltf.input.memory = &budget;
    auto loadStart = std::chrono::steady_clock::now();
    Scene scene = loadSceneFile(o.scene.path, o.scene.gltf, o.scene.size, o.scene.animation);
    printSceneWarnings("trace", scene);
    if (verbose()) std::cerr << "rasterpipe trace: loaded " << o.scene.path << " in " << millisecondsSince(loadStart) << " ms\n";

    debug::TraceRequest request;
    if (o.pixel) {
        debug::PixelSelection pixel = debug::parsePixelSelection("--pixel", *o.pixel, scene);
        request.kind = debug::TraceRequest::Kind::Pixel;
        request.x = pixel.x;
        request.y = pixel.y;
    } else {
        debug::TriangleSelection triangle = debug::parseTriangleSelection("--triangle", *o.triangle, scene);
        request.kind = debug::TraceRequest::Kind::Triangle;
        request.instanceIndex = triangle.instanceIndex;
        request.triangleIndex = triangle.triangleIndex;
    }

    ThreadLimit threadLimit(o.backend.threads);
    debug::PipelineTracer tracer(request, o.scene.path);
    RenderOptions options;
    options.observer = &tracer;
    options.textureLod = o.textureLod;
    options.backend = &tracer;
    options.memory = &budget;
    applyShadingArguments(o.shading, scene, options);
    tracer.setToneMapping(o.shading.toneMapping, o.shading.exposureEv);
    auto traceStart = std::chrono::steady_clock::now();
    RenderResult traced = renderScene(scene, options);
    printRenderWarnings("trace", scene, traced.counts);
    if (verbose()) std::cerr << "rasterpipe trace: traced the frame in " << millisecondsSince(traceStart) << " ms\n";
    if (o.backend.backend != RasterBackendKind::Reference) {
        // The tracer steps through the reference back end; the frame the user asked about is
        // the other back end's, so check that it is the same frame, and say so.
        RenderOptions plain;
        plain.backendKind = o.backend.backend;
        plain.textureLod = o.textureLod;
        // The traced frame stays alive beside this one.
        budget.charge(estimateRenderMemory(scene).framebuffer, "the traced frame", scene.sourcePath, "");
        plain.memory = &budget;
        plain.lights = options.lights;
        plain.shading = options.shading;
        plain.view = options.view;
        bool identical = renderScene(scene, plain).framebuffer.identicalTo(traced.framebuffer);
        if (!identical || !quiet()) {
            std::cerr << "rasterpipe trace: traced with the reference back end, which the tracer steps through; the "
                      << rasterBackendName(o.backend.backend) << " back end renders this frame "
                      << (identical ? "bit-identically (checked)" : "DIFFERENTLY (a bug: please report it)") << "\n";
        }
        if (!identical) return kExitInternalError;
    }

    std::string report;
    if (request.kind == debug::TraceRequest::Kind::Pixel) {
        report = o.json ? debug::formatPixelTraceJson(tracer.pixelTrace()) : debug::formatPixelTraceText(tracer.pixelTrace());
    } else {
        report = o.json ? debug::formatTriangleTraceJson(tracer.triangleTrace())
                        : debug::formatTriangleTraceText(tracer.triangleTrace());
    }
    if (o.output) writeTextFileAtomically(*o.output, report);
    else std::cout << report;
    return kExitSuccess;
}

}  // namespace

}  // namespace rasterpipe::cli
