#include <rasterpipe/debug/pipeline_tracer.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

#include <rasterpipe/raster/fragment_quad.hpp>
#include <rasterpipe/raster/output_merger.hpp>
#include <rasterpipe/raster/sample_pattern.hpp>
#include <rasterpipe/raster/triangle_setup.hpp>

namespace rasterpipe::debug {

namespace {

void readPixel(const Framebuffer& target, int x, int y, std::vector<Vec4f>& colors, std::vector<float>& depths) {
    colors.resize(static_cast<std::size_t>(target.samplesPerPixel()));
    depths.resize(colors.size());
    for (int s = 0; s < target.samplesPerPixel(); ++s) {
        colors[static_cast<std::size_t>(s)] = target.color(x, y, s);
        depths[static_cast<std::size_t>(s)] = target.depth(x, y, s);
    }
}

// What writeSamples makes of the samples `colors`/`depths`: the prediction a record is
// checked against after the real draw.
bool predictionMatches(const std::vector<Vec4f>& colorBefore, const std::vector<float>& depthBefore, std::uint32_t mask,
                       const float* sampleDepths, Vec4f color, const DrawState& state, const std::vector<Vec4f>& colorAfter,
                       const std::vector<float>& depthAfter) {
    const int samples = static_cast<int>(colorBefore.size());
    Framebuffer scratch(1, 1, samples);
    for (int s = 0; s < samples; ++s) {
        scratch.color(0, 0, s) = colorBefore[static_cast<std::size_t>(s)];
        scratch.depth(0, 0, s) = depthBefore[static_cast<std::size_t>(s)];
    }
    if (mask != 0) writeSamples(scratch, 0, 0, mask, sampleDepths, color, state);
    for (int s = 0; s < samples; ++s) {
        if (!(scratch.color(0, 0, s) == colorAfter[static_cast<std::size_t>(s)])) return false;
        if (scratch.depth(0, 0, s) != depthAfter[static_cast<std::size_t>(s)]) return false;
    }
    return true;
}

const char* planeSentence(std::uint8_t outcodeAnd) {
    for (int plane = 0; plane < kFrustumPlaneCount; ++plane)
        if (outcodeAnd & (1u << plane)) return frustumPlaneName(plane);
    return "?";
}

// What `setup` does at pixel (x, y): every sample's edge values, coverage, barycentrics and
// depth, and the edge values and barycentrics at the pixel centre. Coverage 0: no sample.
TracedFragment traceCoverage(const TriangleSetup& setup, int x, int y, int samplesPerPixel) {
    TracedFragment f;
    const auto pattern = samplePattern(samplesPerPixel);
    for (int s = 0; s < static_cast<int>(pattern.size()); ++s) {
        TracedSample sample;
        sample.index = s;
        sample.offset = pattern[static_cast<std::size_t>(s)];
        sample.position = samplePosition(x, y, sample.offset.x, sample.offset.y);
        for (int e = 0; e < 3; ++e) sample.edgeValues[static_cast<std::size_t>(e)] = setup.edges[static_cast<std::size_t>(e)].evaluate(sample.position);
        sample.covered = coversPoint(setup, sample.position);
        sample.lambda = barycentricAt(setup, sample.position);
        sample.depth = static_cast<float>(interpolateDepth(setup, sample.lambda));
        if (sample.covered) f.coverage |= 1u << s;
        f.samples.push_back(sample);
    }
    f.centre = samplePosition(x, y, 0, 0);
    for (int e = 0; e < 3; ++e) f.centreEdgeValues[static_cast<std::size_t>(e)] = setup.edges[static_cast<std::size_t>(e)].evaluate(f.centre);
    // The barycentrics the attributes are interpolated with (of the unsnapped vertices).
    f.centreLambda = attributeBarycentricsAt(setup, Vec2d{x + 0.5, y + 0.5});
    for (int i = 0; i < 3; ++i) f.centreLambdaScreen[static_cast<std::size_t>(setup.originalIndex[static_cast<std::size_t>(i)])] = f.centreLambda[static_cast<std::size_t>(i)];
    return f;
}

}  // namespace

PipelineTracer::PipelineTracer(TraceRequest request, std::string sceneName)
    : request_(request), reference_(makeReferenceBackend()) {
    frame_.scene = std::move(sceneName);
}

bool PipelineTracer::wantsTriangle(std::uint32_t triangleIndex) const {
    if (request_.kind == TraceRequest::Kind::Pixel) return true;
    return instanceIndex_ == request_.instanceIndex && triangleIndex == request_.triangleIndex;
}

void PipelineTracer::onFrameBegin(const Scene& scene, const Mat4d& worldToEye, const Mat4d& eyeToClip, const Viewport&) {
    frame_.width = scene.width;
    frame_.height = scene.height;
    frame_.samplesPerPixel = scene.samples;
    frame_.withAlpha = scene.background.w < 1.0f;
    frame_.background = scene.background;
    frame_.worldToEye = worldToEye;
    frame_.eyeToClip = eyeToClip;
    pixel_ = PixelTrace{};
    pixel_.frame = frame_;
    pixel_.x = request_.x;
    pixel_.y = request_.y;
    triangle_ = TriangleTrace{};
    triangle_.frame = frame_;
    triangle_.fate = "its instance was not drawn (it has no mesh)";
}

void PipelineTracer::onInstanceBegin(std::size_t instanceIndex, const MeshInstance& instance) {
    instanceIndex_ = instanceIndex;
    instance_ = &instance;
    candidates_.clear();
    drawnPieces_.clear();
    visibleLines_.clear();
    visiblePoints_.clear();
    drawCursor_ = 0;
    fragmentTriangle_.clear();
    firstFragmentOfInstance_ = pixel_.fragments.size();
    if (request_.kind == TraceRequest::Kind::Triangle && instanceIndex == request_.instanceIndex) {
        triangle_.drawn = true;
        triangle_.fate = "its mesh has no such triangle";
    }
}

void PipelineTracer::onVertexStages(const WorldSpaceMesh& world, const EyeSpaceMesh& eye, const ClipSpaceMesh& clip) {
    bool keep = request_.kind == TraceRequest::Kind::Pixel || instanceIndex_ == request_.instanceIndex;
    if (!keep) return;
    world_ = world;
    eye_ = eye;
    clip_ = clip;
}

void PipelineTracer::onTriangleClipped(std::uint32_t triangleIndex, const ClipSpaceTriangle& triangle,
                                       const ClippedPolygon& clipped) {
    if (!wantsTriangle(triangleIndex)) return;
    const ObjectSpaceMesh& mesh = *instance_->mesh;
    TriangleJourney journey;
    journey.instanceIndex = instanceIndex_;
    journey.instanceName = instance_->name;
    journey.triangleIndex = triangleIndex;
    journey.modelToWorld = instance_->modelToWorld;
    journey.mirrored = clip_.mirrored;
    journey.doubleSided = instance_->material.doubleSided;
    journey.shader = shadingModelName(instance_->material.shading);
    for (int k = 0; k < 3; ++k) {
        TracedVertex& v = journey.vertices[static_cast<std::size_t>(k)];
        v.meshIndex = mesh.indices[std::size_t{triangleIndex} * 3 + static_cast<std::size_t>(k)];
        v.object = mesh.vertices[v.meshIndex];
        v.world = world_.vertices[v.meshIndex];
        v.eye = eye_.vertices[v.meshIndex];
        v.clip = triangle.vertices[static_cast<std::size_t>(k)];
        v.outcode = clipped.outcodes[k];
        for (int plane = 0; plane < kFrustumPlaneCount; ++plane)
            v.planeDistances[static_cast<std::size_t>(plane)] = planeDistance(v.clip.position, plane);
    }
    journey.clipped = clipped;
    if (request_.kind == TraceRequest::Kind::Triangle) {
        triangle_.journey = journey;
        if (clipped.triviallyRejected) {
            std::uint8_t all = clipped.outcodes[0] & clipped.outcodes[1] & clipped.outcodes[2];
            triangle_.fate = std::string("trivially rejected: all three vertices are outside the ") + planeSentence(all) +
                             " plane";
        } else if (clipped.count == 0) {
            triangle_.fate = "clipped away: nothing of it is inside the frustum";
        } else {
            triangle_.fate = "reached the rasterizer";
        }
    }
    if (clipped.count > 0) candidates_[triangleIndex] = std::move(journey);
}

void PipelineTracer::onTriangleProjected(std::uint32_t triangleIndex, const NdcPolygon& ndc, const ScreenPolygon& screen) {
    auto it = candidates_.find(triangleIndex);
    if (it == candidates_.end()) return;
    if (request_.kind == TraceRequest::Kind::Pixel) {
        // Keep only polygons whose bounding box (one pixel wider for rounding) holds the pixel.
        double minX = screen.vertices[0].position.x, maxX = minX;
        double minY = screen.vertices[0].position.y, maxY = minY;
        for (int i = 1; i < screen.count; ++i) {
            minX = std::min(minX, screen.vertices[static_cast<std::size_t>(i)].position.x);
            maxX = std::max(maxX, screen.vertices[static_cast<std::size_t>(i)].position.x);
            minY = std::min(minY, screen.vertices[static_cast<std::size_t>(i)].position.y);
            maxY = std::max(maxY, screen.vertices[static_cast<std::size_t>(i)].position.y);
        }
        if (request_.x + 1 < minX - 1 || request_.x > maxX + 1 || request_.y + 1 < minY - 1 || request_.y > maxY + 1) {
            candidates_.erase(it);
            return;
        }
    }
    it->second.projected = true;
    it->second.ndc = ndc;
    it->second.screen = screen;
    if (request_.kind == TraceRequest::Kind::Triangle) triangle_.journey = it->second;
}

void PipelineTracer::onScreenTriangle(int pieceIndex, const ScreenTriangle& triangle, Facing facing, bool culled) {
    if (!culled) drawnPieces_.emplace_back(triangle.primitiveIndex, pieceIndex);
    auto it = candidates_.find(triangle.primitiveIndex);
    if (it == candidates_.end()) return;
    TracedPiece piece;
    piece.pieceIndex = pieceIndex;
    piece.polygonVertices = {0, pieceIndex + 1, pieceIndex + 2};
    piece.triangle = triangle;
    piece.facing = facing;
    piece.culled = culled;
    piece.setup = setupTriangle(triangle);
    it->second.faceNormal = triangle.faceNormal;
    it->second.pieces.push_back(piece);
    if (request_.kind == TraceRequest::Kind::Triangle) triangle_.journey = it->second;

    if (request_.kind == TraceRequest::Kind::Pixel && culled) {
        // A culled piece never reaches the back end; say so when it would have covered the pixel.
        const TriangleSetup& setup = piece.setup;
        int x = request_.x, y = request_.y;
        if (setup.doubleArea == 0 || x < setup.minX || x > setup.maxX || y < setup.minY || y > setup.maxY) return;
        TracedFragment f = traceCoverage(setup, x, y, frame_.samplesPerPixel);
        if (f.coverage == 0) return;
        f.piece = static_cast<int>(it->second.pieces.size()) - 1;
        f.verdict = facing == Facing::Degenerate ? "culled: degenerate after snapping to the subpixel grid"
                                                 : "culled: back-facing (the material is not double-sided)";
        pixel_.fragments.push_back(std::move(f));
        fragmentTriangle_.push_back(triangle.primitiveIndex);
    }
}

void PipelineTracer::onLineClipped(std::uint32_t lineIndex, const ClipSpaceLine&, const ClippedLine& clipped) {
    if (clipped.visible) visibleLines_.push_back(lineIndex);
}

void PipelineTracer::onPointTested(std::uint32_t pointIndex, const ClipSpaceVertex&, bool inside) {
    if (inside) visiblePoints_.push_back(pointIndex);
}

void PipelineTracer::onInstanceEnd(std::size_t) {
    // Move the journeys that reached the pixel into the trace, once each.
    std::map<std::uint32_t, std::size_t> journeyOf;
    for (std::size_t i = firstFragmentOfInstance_; i < pixel_.fragments.size(); ++i) {
        std::uint32_t triangle = fragmentTriangle_[i - firstFragmentOfInstance_];
        auto found = journeyOf.find(triangle);
        if (found == journeyOf.end()) {
            pixel_.journeys.push_back(candidates_.at(triangle));
            found = journeyOf.emplace(triangle, pixel_.journeys.size() - 1).first;
        }
        pixel_.fragments[i].journey = found->second;
    }
    fragmentTriangle_.clear();
    firstFragmentOfInstance_ = pixel_.fragments.size();
}

void PipelineTracer::tracePixelBefore(const ScreenTriangle& triangle, std::size_t, int piece, const DrawState& state,
                                      const Framebuffer& target) {
    const TriangleJourney& journey = candidates_.at(triangle.primitiveIndex);
    auto p = std::find_if(journey.pieces.begin(), journey.pieces.end(),
                          [&](const TracedPiece& traced) { return traced.pieceIndex == piece; });
    assert(p != journey.pieces.end());
    const TriangleSetup& setup = p->setup;
    int x = request_.x, y = request_.y;
    if (x < 0 || y < 0 || x >= target.width() || y >= target.height()) return;
    if (setup.doubleArea == 0 || x < setup.minX || x > setup.maxX || y < setup.minY || y > setup.maxY) return;
    TracedFragment f = traceCoverage(setup, x, y, target.samplesPerPixel());
    if (f.coverage == 0) return;
    float sampleDepths[kMaxSamplesPerPixel] = {};
    for (TracedSample& sample : f.samples) {
        sample.storedDepth = target.depth(x, y, sample.index);
        if (sample.covered) sampleDepths[sample.index] = sample.depth;
    }
    f.passedDepth = depthTestSamples(target, x, y, f.coverage, sampleDepths, state);
    for (TracedSample& sample : f.samples) sample.passedDepth = (f.passedDepth >> sample.index) & 1u;
    f.piece = static_cast<int>(p - journey.pieces.begin());
    f.depthTest = state.depthTest;
    f.depthWrite = state.depthWrite;
    f.blended = state.blend == BlendMode::AlphaOver;
    // Perspective-correct barycentrics relative to the input triangle: the clipped vertices'
    // weights are linear in clip space, so blend them with λᵢ/wᵢ (Heckbert & Moreton 1991).
    double sum = 0;
    Vec3d original{0, 0, 0};
    for (int j = 0; j < 3; ++j) {
        double q = f.centreLambdaScreen[static_cast<std::size_t>(j)] * triangle.vertices[static_cast<std::size_t>(j)].inverseW;
        original += journey.clipped.vertices[static_cast<std::size_t>(p->polygonVertices[static_cast<std::size_t>(j)])].weights * q;
        sum += q;
    }
    f.centreLambdaOriginal = original / sum;
    readPixel(target, x, y, f.colorBefore, f.depthBefore);
    if (f.passedDepth != 0) {
        f.shaded = true;
        f.output = shadeFragment(*state.shader, setup, triangle, x, y, state.textureLod, target.height(), &f.input);
    }
    int covered = std::popcount(f.coverage), passed = std::popcount(f.passedDepth);
    std::string ofCovered = std::to_string(passed) + " of " + std::to_string(covered) + " covered sample" + (covered == 1 ? "" : "s");
    if (f.passedDepth == 0) f.verdict = "depth test failed on every covered sample: hidden";
    else if (f.output.discard) f.verdict = "shaded, then discarded by the shader (alpha mask): nothing written";
    else f.verdict = std::string(f.blended ? "blended into " : "written to ") + ofCovered + (f.depthWrite ? "" : " (no depth write)");
    pendingFragment_ = std::move(f);
    fragmentTriangle_.push_back(triangle.primitiveIndex);
}

void PipelineTracer::tracePixelAfter(const DrawState& state, const Framebuffer& target) {
    if (!pendingFragment_) return;
    TracedFragment& f = *pendingFragment_;
    readPixel(target, request_.x, request_.y, f.colorAfter, f.depthAfter);
    float sampleDepths[kMaxSamplesPerPixel] = {};
    for (const TracedSample& s : f.samples) sampleDepths[s.index] = s.depth;
    std::uint32_t mask = f.shaded && !f.output.discard ? f.passedDepth : 0u;
    f.matchesRender = predictionMatches(f.colorBefore, f.depthBefore, mask, sampleDepths, f.output.color, state,
                                        f.colorAfter, f.depthAfter);
    pixel_.fragments.push_back(std::move(f));
    pendingFragment_.reset();
}

void PipelineTracer::traceTriangleBefore(const ScreenTriangle& triangle, int piece, const DrawState& state,
                                         const Framebuffer& target) {
    pendingVisits_.clear();
    pendingColorBefore_.clear();
    pendingDepthBefore_.clear();
    pendingSampleDepths_.clear();
    pendingShadedColor_.clear();
    pendingState_ = state;
    TriangleJourney& journey = triangle_.journey;
    auto p = std::find_if(journey.pieces.begin(), journey.pieces.end(),
                          [&](const TracedPiece& traced) { return traced.pieceIndex == piece; });
    assert(p != journey.pieces.end());
    pendingPiece_ = static_cast<int>(p - journey.pieces.begin());
    const TriangleSetup setup = setupTriangle(triangle);
    if (setup.doubleArea == 0) return;
    const auto pattern = samplePattern(target.samplesPerPixel());
    int x0 = std::max(setup.minX, 0), x1 = std::min(setup.maxX, target.width() - 1);
    int y0 = std::max(setup.minY, 0), y1 = std::min(setup.maxY, target.height() - 1);
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            std::array<float, kMaxSamplesPerPixel> depths{};
            std::uint32_t coverage = 0;
            for (int s = 0; s < static_cast<int>(pattern.size()); ++s) {
                FixedPoint2 position = samplePosition(x, y, pattern[static_cast<std::size_t>(s)].x, pattern[static_cast<std::size_t>(s)].y);
                if (!coversPoint(setup, position)) continue;
                coverage |= 1u << s;
                depths[static_cast<std::size_t>(s)] = static_cast<float>(interpolateDepth(setup, barycentricAt(setup, position)));
            }
            if (coverage == 0) continue;
            TracedPixelVisit visit;
            visit.x = x;
            visit.y = y;
            visit.piece = p->pieceIndex;
            visit.coverage = coverage;
            visit.passedDepth = depthTestSamples(target, x, y, coverage, depths.data(), state);
            Vec4f color;
            if (visit.passedDepth != 0) {
                visit.shaded = true;
                FragmentOutput out = shadeFragment(*state.shader, setup, triangle, x, y, state.textureLod, target.height());
                visit.discarded = out.discard;
                visit.written = !out.discard;
                color = out.color;
            }
            std::vector<Vec4f> colors;
            std::vector<float> stored;
            readPixel(target, x, y, colors, stored);
            pendingVisits_.push_back(visit);
            pendingColorBefore_.push_back(std::move(colors));
            pendingDepthBefore_.push_back(std::move(stored));
            pendingSampleDepths_.push_back(depths);
            pendingShadedColor_.push_back(color);
        }
    }
}

void PipelineTracer::traceTriangleAfter(const Framebuffer& target) {
    if (pendingPiece_ < 0) return;
    TracedPiece& piece = triangle_.journey.pieces[static_cast<std::size_t>(pendingPiece_)];
    for (std::size_t i = 0; i < pendingVisits_.size(); ++i) {
        TracedPixelVisit& visit = pendingVisits_[i];
        readPixel(target, visit.x, visit.y, visit.colorAfter, visit.depthAfter);
        std::uint32_t mask = visit.written ? visit.passedDepth : 0u;
        if (!predictionMatches(pendingColorBefore_[i], pendingDepthBefore_[i], mask, pendingSampleDepths_[i].data(),
                               pendingShadedColor_[i], pendingState_, visit.colorAfter, visit.depthAfter)) {
            triangle_.matchesRender = false;
        }
        ++piece.pixelsCovered;
        piece.samplesCovered += static_cast<std::uint64_t>(std::popcount(visit.coverage));
        if (visit.passedDepth) ++piece.pixelsPassedDepth;
        if (visit.discarded) ++piece.fragmentsDiscarded;
        if (visit.written) {
            ++piece.pixelsWritten;
            piece.samplesPassedDepth += static_cast<std::uint64_t>(std::popcount(visit.passedDepth));
        }
        triangle_.pixels.push_back(std::move(visit));
    }
    triangle_.samplesCovered += piece.samplesCovered;
    triangle_.samplesPassedDepth += piece.samplesPassedDepth;
    triangle_.fragmentsDiscarded += piece.fragmentsDiscarded;
    pendingVisits_.clear();
    pendingPiece_ = -1;
}

RasterStatistics PipelineTracer::drawTriangles(std::span<const ScreenTriangle> triangles, const DrawState& state,
                                               Framebuffer& target) {
    RasterStatistics stats;
    const bool pixelMode = request_.kind == TraceRequest::Kind::Pixel;
    const bool watchPixel = tracesPixelIn(target);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const ScreenTriangle& t = triangles[i];
        // The renderer submits exactly the pieces it did not cull, in the order it observed them.
        assert(drawCursor_ < drawnPieces_.size() && drawnPieces_[drawCursor_].first == t.primitiveIndex);
        int piece = drawCursor_ < drawnPieces_.size() ? drawnPieces_[drawCursor_].second : 0;
        ++drawCursor_;
        bool traced = candidates_.count(t.primitiveIndex) != 0;
        std::vector<Vec4f> colorBefore;
        std::vector<float> depthBefore;
        if (watchPixel) readPixel(target, request_.x, request_.y, colorBefore, depthBefore);
        if (traced) {
            if (pixelMode) tracePixelBefore(t, 0, piece, state, target);
            else traceTriangleBefore(t, piece, state, target);
        }
        const bool recorded = pendingFragment_.has_value();
        stats += reference_->drawTriangles(triangles.subspan(i, 1), state, target);
        if (traced) {
            if (pixelMode) tracePixelAfter(state, target);
            else traceTriangleAfter(target);
        }
        if (watchPixel && !recorded) {
            std::vector<Vec4f> colorAfter;
            std::vector<float> depthAfter;
            readPixel(target, request_.x, request_.y, colorAfter, depthAfter);
            if (colorAfter != colorBefore || depthAfter != depthBefore) ++pixel_.unexplainedChanges;
        }
    }
    return stats;
}

namespace {

// Draws `primitives` one at a time through `drawOne` and, for each one that changed pixel
// (x, y), hands `record` its index and the pixel's samples before and after.
template <typename Primitive, typename DrawOne, typename Record>
RasterStatistics drawOneByOneWatchingPixel(std::span<const Primitive> primitives, Framebuffer& target, int x, int y,
                                           DrawOne drawOne, Record record) {
    RasterStatistics stats;
    for (std::size_t i = 0; i < primitives.size(); ++i) {
        TracedPrimitiveWrite write;
        readPixel(target, x, y, write.colorBefore, write.depthBefore);
        stats += drawOne(primitives.subspan(i, 1));
        readPixel(target, x, y, write.colorAfter, write.depthAfter);
        if (write.colorBefore == write.colorAfter && write.depthBefore == write.depthAfter) continue;
        record(i, std::move(write));
    }
    return stats;
}

}  // namespace

bool PipelineTracer::tracesPixelIn(const Framebuffer& target) const {
    return request_.kind == TraceRequest::Kind::Pixel && request_.x >= 0 && request_.y >= 0 &&
           request_.x < target.width() && request_.y < target.height();
}

void PipelineTracer::recordOtherWrite(TracedPrimitiveWrite&& write, const char* kind, std::uint32_t index) {
    write.instanceIndex = instanceIndex_;
    write.instanceName = instance_->name;
    write.kind = kind;
    write.index = index;
    pixel_.otherWrites.push_back(std::move(write));
}

RasterStatistics PipelineTracer::drawLines(std::span<const ScreenLine> lines, const DrawState& state, Framebuffer& target) {
    if (!tracesPixelIn(target)) return reference_->drawLines(lines, state, target);
    return drawOneByOneWatchingPixel(
        lines, target, request_.x, request_.y,
        [&](std::span<const ScreenLine> one) { return reference_->drawLines(one, state, target); },
        [&](std::size_t i, TracedPrimitiveWrite&& write) {
            recordOtherWrite(std::move(write), "line",
                             i < visibleLines_.size() ? visibleLines_[i] : static_cast<std::uint32_t>(i));
        });
}

RasterStatistics PipelineTracer::drawPoints(std::span<const ScreenVertex> points, const DrawState& state,
                                            Framebuffer& target) {
    if (!tracesPixelIn(target)) return reference_->drawPoints(points, state, target);
    return drawOneByOneWatchingPixel(
        points, target, request_.x, request_.y,
        [&](std::span<const ScreenVertex> one) { return reference_->drawPoints(one, state, target); },
        [&](std::size_t i, TracedPrimitiveWrite&& write) {
            recordOtherWrite(std::move(write), "point",
                             i < visiblePoints_.size() ? visiblePoints_[i] : static_cast<std::uint32_t>(i));
        });
}

void PipelineTracer::onFrameEnd(const Framebuffer& framebuffer) {
    LinearImage resolved = framebuffer.resolve();
    LinearImage display = resolved;
    pixel_.toneMapped = toneMapper_ != ToneMapper::None || exposureEv_ != 0;
    if (pixel_.toneMapped) {
        toneMapImage(display, toneMapper_, exposureEv_);
        pixel_.toneMapping = toneMapperName(toneMapper_);
        pixel_.exposureEv = exposureEv_;
    }
    Srgb8Image encoded = encodeToSrgb8(display, frame_.withAlpha);
    auto finalOf = [&](int x, int y, Vec4f& linear, std::array<std::uint8_t, 4>& srgb) {
        linear = resolved.at(x, y);
        pixel_.finalToneMapped = display.at(x, y);
        std::size_t base = (static_cast<std::size_t>(y) * encoded.width + x) * encoded.channels;
        srgb = {0, 0, 0, 255};
        for (int c = 0; c < encoded.channels; ++c) srgb[static_cast<std::size_t>(c)] = encoded.bytes[base + c];
    };
    if (request_.kind == TraceRequest::Kind::Pixel) {
        if (request_.x >= 0 && request_.y >= 0 && request_.x < framebuffer.width() && request_.y < framebuffer.height()) {
            readPixel(framebuffer, request_.x, request_.y, pixel_.finalSamples, pixel_.finalDepths);
            finalOf(request_.x, request_.y, pixel_.finalLinear, pixel_.finalSrgb8);
        }
        return;
    }
    // A pixel on the edge between two fan pieces is visited by both: count pixels once.
    struct PixelFlags {
        bool passed = false, written = false, visible = true;
    };
    std::map<std::pair<int, int>, PixelFlags> unique;
    for (TracedPixelVisit& visit : triangle_.pixels) {
        PixelFlags& flags = unique[{visit.y, visit.x}];
        flags.passed = flags.passed || visit.passedDepth != 0;
        if (!visit.written) continue;
        bool same = true;
        for (int s = 0; s < framebuffer.samplesPerPixel(); ++s) {
            if (!(visit.passedDepth & (1u << s))) continue;
            same = same && framebuffer.color(visit.x, visit.y, s) == visit.colorAfter[static_cast<std::size_t>(s)] &&
                   framebuffer.depth(visit.x, visit.y, s) == visit.depthAfter[static_cast<std::size_t>(s)];
        }
        visit.visibleAtEnd = same;
        flags.written = true;
        flags.visible = flags.visible && same;
    }
    for (const auto& [pixel, flags] : unique) {
        ++triangle_.pixelsCovered;
        if (flags.passed) ++triangle_.pixelsPassedDepth;
        if (flags.written) ++triangle_.pixelsWritten;
        if (flags.written && flags.visible) ++triangle_.pixelsVisibleAtEnd;
    }
    if (triangle_.drawn && triangle_.journey.projected) {
        bool anyDrawn = false;
        for (const TracedPiece& piece : triangle_.journey.pieces) anyDrawn = anyDrawn || !piece.culled;
        if (triangle_.journey.pieces.empty()) triangle_.fate = "nothing left after triangulation";
        else if (!anyDrawn) {
            triangle_.fate = triangle_.journey.pieces.front().facing == Facing::Degenerate
                                 ? "culled: degenerate after snapping to the subpixel grid"
                                 : "culled: back-facing (the material is not double-sided)";
        } else if (triangle_.pixelsCovered == 0) {
            triangle_.fate = "rasterized, but it covers no sample (it falls between sample positions)";
        } else {
            triangle_.fate = "rasterized: " + std::to_string(triangle_.pixelsCovered) + " pixels covered, " +
                             std::to_string(triangle_.pixelsWritten) + " written after the depth test, " +
                             std::to_string(triangle_.pixelsVisibleAtEnd) + " still visible in the final image";
        }
    }
}

}  // namespace rasterpipe::debug
