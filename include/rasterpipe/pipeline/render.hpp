// The whole display pipeline for a scene (Parent ch. 2, "Display pipeline"): for every mesh
// instance, object → world → eye → clip → frustum clipping → perspective divide → screen →
// rasterization → fragment shading → framebuffer. Each arrow is one named stage function
// (see docs/architecture.md); this file only strings them together.
//
// Implements: the front-end stages in parallel over pieces of a mesh when nothing observes
// them (results gathered in submission order, so the frame is the same for any thread count),
// one triangle after the other when an observer (the debugger) watches; draw order (opaque and masked instances in scene order, then blended ones from
// back to front by the eye-space depth of their bounding-box centre, glTF 2.0 §3.9.4), the
// default lights, triangles, lines and points.
// Does not implement: order-independent transparency (intersecting blended meshes can sort
// wrongly, as in any per-object sort).
#pragma once

#include <cstdint>
#include <optional>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/pipeline/object_to_world.hpp>
#include <rasterpipe/pipeline/shader_choice.hpp>
#include <rasterpipe/raster/backend_factory.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

class PipelineObserver;  // pipeline_observer.hpp
class MemoryBudget;      // io/memory_budget.hpp

// Which lights light the frame (`--lights`; docs/shading.md, "Default lighting"):
// File: the scene's lights and environment, or the default lighting when it has neither;
// Default: the default lighting whatever the scene has (an --environment still replaces the
// studio environment); None: no light at all (emission and unlit materials only).
enum class LightSelection { File, Default, None };

// Which front end runs stages 1–6 (src/pipeline/front_end_choice.hpp): both give the same
// screen triangles, bit for bit; the stepwise one calls every named stage for every vertex and
// triangle, so that a debugger's breakpoints on them stop where docs/debugging.md says.
enum class FrontEnd {
    Automatic,  // stepwise under a debugger or with an observer, fused otherwise
    Stepwise,
    Fused,      // per-vertex stages fused; only triangles that need clipping meet clipToFrustum
};

struct RenderOptions {
    Precision precision = Precision::Double;
    RasterBackend* backend = nullptr;  // when null, a back end of `backendKind` made for this frame
    RasterBackendKind backendKind = kDefaultRasterBackend;
    // Draw the frame as one (RasterBackend::beginFrame): the tiled back end then shades only
    // the visible fragments of opaque draws. The picture is the same either way.
    bool hideSurfaces = true;
    PipelineObserver* observer = nullptr;  // told what every stage produced (the debugger); none when null
    FrontEnd frontEnd = FrontEnd::Automatic;  // an observer always gets the stepwise one
    TextureLodRule textureLod = kDefaultTextureLodRule;  // texture level of detail (scene/texture.hpp)
    bool measureTimes = false;  // time the stages (FrontEndTimes, RasterTimes); a little slower
    // When set, the render is refused (InputError) before anything is allocated unless what it
    // takes fits beside what the budget has charged (render_memory.hpp, --max-memory).
    const MemoryBudget* memory = nullptr;
    LightSelection lights = LightSelection::File;
    std::optional<ShadingModel> shading;  // every material drawn by this shader when set (--shader)
    // A debug view instead of the lit colour (--shader NAME, shader_choice.hpp; docs/shading.md).
    std::optional<DebugView> view;
    // The view's quantity as the shader wrote it, without its finishing step: the depth view's
    // distances instead of its grey ramp (the depth AOV), the overdraw view's counts in red.
    bool rawView = false;
};

// What happened to the triangles of a frame, stage by stage (`--stats`).
struct PipelineCounts {
    std::uint64_t trianglesSubmitted = 0;          // triangles in
    std::uint64_t trianglesTriviallyAccepted = 0;  // every vertex inside every plane
    std::uint64_t trianglesTriviallyRejected = 0;  // every vertex outside one plane
    std::uint64_t trianglesClipped = 0;            // cut by at least one plane
    std::uint64_t trianglesClippedAway = 0;        // cut, and nothing left
    std::uint64_t fanPieces = 0;                   // screen triangles made from the clipped polygons
    std::uint64_t piecesBackFacing = 0;            // … culled as back-facing
    std::uint64_t piecesDegenerate = 0;            // … dropped: zero area after snapping
    std::uint64_t screenTrianglesDrawn = 0;        // … handed to the back end
    // Triangles, lines and points dropped because a vertex, or what the divide made of it, was
    // not finite (NaN or infinite) after the transforms (finite_guard.hpp).
    std::uint64_t primitivesNonFinite = 0;
    RasterStatistics raster;

    // Fan pieces culled either way.
    std::uint64_t piecesCulled() const { return piecesBackFacing + piecesDegenerate; }

    // Sums the front-end counts (not `raster`, which back ends add themselves).
    PipelineCounts& addFrontEnd(const PipelineCounts& o);
};

// Wall time of the front-end stages of a frame, in milliseconds (`--stats`); the back end's
// are in counts.raster.times.
struct FrontEndTimes {
    double vertexMs = 0;  // object → world → eye → clip
    double clipMs = 0;    // clipping, divide, viewport, fan, culling
};

struct RenderResult {
    Framebuffer framebuffer;
    PipelineCounts counts;
    FrontEndTimes times;
};

RenderResult renderScene(const Scene& scene, const RenderOptions& options = {});

// The lights the Lambert shader gets in a scene without lights: a key light from the upper
// left behind the camera and an ambient term, both fixed to the camera (docs/shading.md).
std::vector<Light> defaultLights(const Camera& camera);

}  // namespace rasterpipe
