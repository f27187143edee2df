// Stage 7 and 8: the rasterizer back end. It turns screen-space primitives into fragments,
// runs the fragment shader and merges the result into the framebuffer (depth test, blend).
//
// This interface is the seam for faster back ends: a tiled, multi-threaded or SIMD back end
// implements RasterBackend and keeps every earlier stage as it is. The reference back end
// (makeReferenceBackend) is the straightforward one and stays available as the reference
// path that tests and the debugger compare against.
//
// Contract every back end keeps: primitives are merged in submission order (so blending and
// depth ties are deterministic), coverage follows the top-left rule at the sample positions
// of sample_pattern.hpp, depth test is LESS against a buffer cleared to 1.
// Does not implement: stencil, depth bias, logic ops.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include <rasterpipe/image/framebuffer.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/raster/fragment_shader.hpp>

namespace rasterpipe {

enum class BlendMode {
    Replace,    // opaque and alpha-masked materials
    AlphaOver,  // straight-alpha "over": dst = src·a + dst·(1 − a)
    Add,        // dst = dst + src, every channel: the overdraw view counts fragments with it
};

struct DrawState {
    const FragmentShader* shader = nullptr;
    bool depthTest = true;
    bool depthWrite = true;
    BlendMode blend = BlendMode::Replace;
    TextureLodRule textureLod = kDefaultTextureLodRule;  // how fragment inputs get their derivatives
    bool measureTimes = false;  // fill RasterStatistics::times (costs a clock read per batch)
};

// A line segment in screen space (after clipping and the divide).
struct ScreenLine {
    std::array<ScreenVertex, 2> vertices;
};

// Where a back end's time went, in milliseconds, when DrawState::measureTimes asks. Setup,
// binning and rasterization are wall time; shading is the time spent inside the shader summed
// over threads (it is part of the rasterization's wall time).
struct RasterTimes {
    double setupMs = 0;
    double binMs = 0;
    double rasterMs = 0;
    double shadeMs = 0;

    RasterTimes& operator+=(const RasterTimes& o) {
        setupMs += o.setupMs;
        binMs += o.binMs;
        rasterMs += o.rasterMs;
        shadeMs += o.shadeMs;
        return *this;
    }
};

struct RasterStatistics {
    std::uint64_t trianglesRasterized = 0;
    std::uint64_t fragmentsShaded = 0;         // pixels for which the shader ran
    std::uint64_t fragmentsDiscarded = 0;      // … and discarded (alpha mask)
    std::uint64_t fragmentsDepthRejected = 0;  // covered pixels whose every covered sample failed depth
    std::uint64_t fragmentsHidden = 0;         // passed depth, then hidden by a later fragment before shading
    std::uint64_t samplesCovered = 0;
    std::uint64_t samplesPassedDepth = 0;      // … and written
    RasterTimes times;

    RasterStatistics& operator+=(const RasterStatistics& o) {
        trianglesRasterized += o.trianglesRasterized;
        fragmentsShaded += o.fragmentsShaded;
        fragmentsDiscarded += o.fragmentsDiscarded;
        fragmentsDepthRejected += o.fragmentsDepthRejected;
        fragmentsHidden += o.fragmentsHidden;
        samplesCovered += o.samplesCovered;
        samplesPassedDepth += o.samplesPassedDepth;
        times += o.times;
        return *this;
    }
};

class RasterBackend {
public:
    virtual ~RasterBackend() = default;
    virtual const char* name() const = 0;

    // Triangles must not be degenerate after snapping and must carry frontFacing
    // (back_face_cull.hpp); every vertex lies inside the viewport up to rounding.
    virtual RasterStatistics drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState& state,
                                           Framebuffer& target) = 0;

    // A frame: between beginFrame and endFrame, a back end may hold draws back and merge them
    // later (the tiled back end shades only the visible fragments of opaque draws), keeping
    // every clause above, so that the framebuffer is complete only when endFrame returns; the
    // shaders and triangles given must stay alive until then. Statistics of held-back draws
    // are returned by endFrame. Outside a frame every draw is complete when it returns.
    virtual void beginFrame(Framebuffer& target) { (void)target; }
    virtual RasterStatistics endFrame(Framebuffer& target) {
        (void)target;
        return {};
    }
    // One-pixel-wide lines: the pixel whose centre is nearest the line along the minor axis,
    // for each pixel centre crossed along the major axis (half-open at the end point).
    // Lines and points default to the shared rasterizer of line_point_rasterizer.hpp, which
    // every back end uses today (they are a small part of any scene).
    virtual RasterStatistics drawLines(std::span<const ScreenLine> lines, const DrawState& state,
                                       Framebuffer& target);
    // Points of size 1: the pixel that contains the point.
    virtual RasterStatistics drawPoints(std::span<const ScreenVertex> points, const DrawState& state,
                                        Framebuffer& target);
};

std::unique_ptr<RasterBackend> makeReferenceBackend();  // reference_backend.cpp
std::unique_ptr<RasterBackend> makeTiledBackend();      // tiled_backend.cpp

}  // namespace rasterpipe
