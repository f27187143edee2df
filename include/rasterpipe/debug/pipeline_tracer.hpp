// The pipeline tracer: records what a real renderScene call did to one pixel or to one
// triangle (trace_records.hpp).
//
// It is two things at once, plugged into RenderOptions:
// - a PipelineObserver (pipeline_observer.hpp): it keeps the stage outputs of the triangles
//   that can matter (for a pixel: those whose screen polygon's bounding box holds it);
// - a RasterBackend that delegates every primitive, one at a time and in order, to the
//   reference back end. Around each delegated triangle that touches the traced pixel it
//   evaluates the public triangle_setup / output_merger functions the reference back end
//   uses (coverage, barycentrics, depth, depth test against the stored depth, the shader
//   input), and afterwards checks the framebuffer: TracedFragment::matchesRender is false if
//   the samples after the draw differ from what the record predicts.
// So the render is the ordinary one (same image, same counts), only slower.
//
// Does not implement: tracing with a back end other than the reference one.
#pragma once

#include <rasterpipe/image/tone_mapping.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rasterpipe/debug/trace_records.hpp>
#include <rasterpipe/pipeline/pipeline_observer.hpp>
#include <rasterpipe/raster/raster_backend.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::debug {

struct TraceRequest {
    enum class Kind { Pixel, Triangle };
    Kind kind = Kind::Pixel;
    int x = 0, y = 0;                 // Pixel
    std::size_t instanceIndex = 0;    // Triangle
    std::uint32_t triangleIndex = 0;  // Triangle
};

class PipelineTracer final : public PipelineObserver, public RasterBackend {
public:
    explicit PipelineTracer(TraceRequest request, std::string sceneName = {});

    // PipelineObserver
    void onFrameBegin(const Scene&, const Mat4d& worldToEye, const Mat4d& eyeToClip, const Viewport&) override;
    void onInstanceBegin(std::size_t instanceIndex, const MeshInstance&) override;
    void onVertexStages(const WorldSpaceMesh&, const EyeSpaceMesh&, const ClipSpaceMesh&) override;
    void onTriangleClipped(std::uint32_t triangleIndex, const ClipSpaceTriangle&, const ClippedPolygon&) override;
    void onTriangleProjected(std::uint32_t triangleIndex, const NdcPolygon&, const ScreenPolygon&) override;
    void onScreenTriangle(int pieceIndex, const ScreenTriangle&, Facing, bool culled) override;
    void onLineClipped(std::uint32_t lineIndex, const ClipSpaceLine&, const ClippedLine&) override;
    void onPointTested(std::uint32_t pointIndex, const ClipSpaceVertex&, bool inside) override;
    void onInstanceEnd(std::size_t instanceIndex) override;
    void onFrameEnd(const Framebuffer&) override;

    // RasterBackend
    const char* name() const override { return "trace(reference)"; }
    RasterStatistics drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState& state,
                                   Framebuffer& target) override;
    RasterStatistics drawLines(std::span<const ScreenLine> lines, const DrawState& state, Framebuffer& target) override;
    RasterStatistics drawPoints(std::span<const ScreenVertex> points, const DrawState& state,
                                Framebuffer& target) override;

    // The tone mapping the render command would apply (--tone-mapping, --exposure): the final
    // pixel's sRGB8 value is then that of the tone-mapped pixel, as the PNG holds it.
    void setToneMapping(ToneMapper mapper, double exposureEv) {
        toneMapper_ = mapper;
        exposureEv_ = exposureEv;
    }

    // The results, complete after renderScene returned.
    const PixelTrace& pixelTrace() const { return pixel_; }
    const TriangleTrace& triangleTrace() const { return triangle_; }

private:
    ToneMapper toneMapper_ = ToneMapper::None;
    double exposureEv_ = 0;
    bool wantsTriangle(std::uint32_t triangleIndex) const;
    // True in pixel mode when the traced pixel lies inside `target`.
    bool tracesPixelIn(const Framebuffer& target) const;
    // Adds a line's or point's change of the traced pixel to the trace.
    void recordOtherWrite(TracedPrimitiveWrite&& write, const char* kind, std::uint32_t index);
    void tracePixelBefore(const ScreenTriangle&, std::size_t journey, int piece, const DrawState&, const Framebuffer&);
    void tracePixelAfter(const DrawState&, const Framebuffer&);
    void traceTriangleBefore(const ScreenTriangle&, int piece, const DrawState&, const Framebuffer&);
    void traceTriangleAfter(const Framebuffer&);

    TraceRequest request_;
    std::unique_ptr<RasterBackend> reference_;
    TraceFrame frame_;
    PixelTrace pixel_;
    TriangleTrace triangle_;

    // The current instance.
    std::size_t instanceIndex_ = 0;
    const MeshInstance* instance_ = nullptr;
    WorldSpaceMesh world_;
    EyeSpaceMesh eye_;
    ClipSpaceMesh clip_;
    std::map<std::uint32_t, TriangleJourney> candidates_;  // triangle index → journey so far
    std::uint32_t lastTriangle_ = 0;
    std::vector<std::pair<std::uint32_t, int>> drawnPieces_;  // (triangle, piece) per drawn triangle
    std::vector<std::uint32_t> visibleLines_, visiblePoints_;
    std::size_t drawCursor_ = 0;
    std::optional<TracedFragment> pendingFragment_;            // pixel mode, around one draw
    std::vector<std::uint32_t> fragmentTriangle_;              // pixel mode: triangle of each fragment
    std::size_t firstFragmentOfInstance_ = 0;
    std::vector<TracedPixelVisit> pendingVisits_;              // triangle mode, around one draw
    std::vector<std::vector<Vec4f>> pendingColorBefore_;
    std::vector<std::vector<float>> pendingDepthBefore_;
    std::vector<std::array<float, kMaxSamplesPerPixel>> pendingSampleDepths_;
    std::vector<Vec4f> pendingShadedColor_;
    DrawState pendingState_;
    int pendingPiece_ = -1;
};

}  // namespace rasterpipe::debug
