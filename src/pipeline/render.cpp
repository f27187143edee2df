#include <rasterpipe/pipeline/render.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include <rasterpipe/pipeline/back_face_cull.hpp>
#include <rasterpipe/pipeline/clip_to_frustum.hpp>
#include <rasterpipe/pipeline/eye_to_clip.hpp>
#include <rasterpipe/pipeline/finite_guard.hpp>
#include <rasterpipe/pipeline/ndc_to_screen.hpp>
#include <rasterpipe/pipeline/perspective_divide.hpp>
#include <rasterpipe/pipeline/pipeline_observer.hpp>
#include <rasterpipe/pipeline/primitive_assembly.hpp>
#include <rasterpipe/pipeline/render_memory.hpp>
#include <rasterpipe/pipeline/world_to_eye.hpp>
#include <rasterpipe/raster/stage_clock.hpp>
#include <rasterpipe/parallel/parallel_for.hpp>

#include "frame_lighting.hpp"
#include "frame_shaders.hpp"
#include "front_end_choice.hpp"
#include "fused_front_end.hpp"
#include "triangle_stages.hpp"

namespace rasterpipe {

namespace {

// Stages 1–3 for one instance.
ClipSpaceMesh vertexStages(const MeshInstance& instance, const Mat4d& worldToEye, const Mat4d& eyeToClip,
                           Precision precision, PipelineObserver* observer) {
    WorldSpaceMesh world = transformObjectToWorld(*instance.mesh, instance.modelToWorld, precision);
    EyeSpaceMesh eye = transformWorldToEye(world, worldToEye);
    ClipSpaceMesh clip = projectEyeToClip(eye, eyeToClip);
    if (observer) observer->onVertexStages(world, eye, clip);
    return clip;
}

// Stages 4–6 and culling for the triangles of one instance, through the named stages: one
// after the other for an observer, which must see them in order; otherwise in parallel
// pieces, gathered in order.
void triangleStages(const ObjectSpaceMesh& mesh, const ClipSpaceMesh& clip, const Viewport& viewport,
                    bool doubleSided, ScreenTriangleList& out, PipelineCounts& counts,
                    PipelineObserver* observer, std::vector<TriangleStagesPiece>& pieces) {
    auto perTriangle = [&](std::size_t i, std::vector<ScreenTriangle>& pieceOut, PipelineCounts& pieceCounts,
                           TriangleStagesScratch& scratch) {
        ++pieceCounts.trianglesSubmitted;
        ClipSpaceTriangle triangle = assembleClipSpaceTriangle(clip, mesh.indices, i);
        runTriangleStages(static_cast<std::uint32_t>(i), triangle, clip.mirrored, viewport, doubleSided, pieceOut,
                          pieceCounts, observer, scratch);
    };
    const std::size_t triangleCount = mesh.indices.size() / 3;
    if (observer) {
        auto scratch = std::make_unique<TriangleStagesScratch>();
        std::vector<ScreenTriangle> inOrder;
        for (std::size_t i = 0; i < triangleCount; ++i) perTriangle(i, inOrder, counts, *scratch);
        out.insert(out.end(), inOrder.begin(), inOrder.end());
        return;
    }
    runTrianglesInPieces(triangleCount, pieces, out, counts, perTriangle);
}

void lineStages(const ObjectSpaceMesh& mesh, const ClipSpaceMesh& clip, const Viewport& viewport,
                std::vector<ScreenLine>& out, PipelineCounts& counts, PipelineObserver* observer) {
    for (std::size_t i = 0; i + 1 < mesh.indices.size(); i += 2) {
        ClipSpaceLine line{{clip.vertices.at(mesh.indices[i]), clip.vertices.at(mesh.indices[i + 1])}};
        if (!isFiniteVertex(line.vertices[0]) || !isFiniteVertex(line.vertices[1])) {
            ++counts.primitivesNonFinite;
            continue;
        }
        ClippedLine clipped = clipLineToFrustum(line);
        if (observer) observer->onLineClipped(static_cast<std::uint32_t>(i / 2), line, clipped);
        if (!clipped.visible) continue;
        ScreenLine s;
        for (int k = 0; k < 2; ++k) {
            const Vec4d& p = clipped.vertices[k].position;
            NdcVertex ndc{p.xyz() / p.w, 1.0 / p.w, clipped.vertices[k].varyings};
            s.vertices[k] = mapNdcVertexToScreen(ndc, viewport);
        }
        if (!isFiniteScreenVertex(s.vertices[0]) || !isFiniteScreenVertex(s.vertices[1])) {
            ++counts.primitivesNonFinite;
            continue;
        }
        out.push_back(s);
    }
}

void pointStages(const ObjectSpaceMesh& mesh, const ClipSpaceMesh& clip, const Viewport& viewport,
                 std::vector<ScreenVertex>& out, PipelineCounts& counts, PipelineObserver* observer) {
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const ClipSpaceVertex& v = clip.vertices.at(mesh.indices[i]);
        if (!isFiniteVertex(v)) {
            ++counts.primitivesNonFinite;
            continue;
        }
        bool inside = isPointInsideFrustum(v);
        if (observer) observer->onPointTested(static_cast<std::uint32_t>(i), v, inside);
        if (!inside) continue;
        NdcVertex ndc{v.position.xyz() / v.position.w, 1.0 / v.position.w, v.varyings};
        ScreenVertex screen = mapNdcVertexToScreen(ndc, viewport);
        if (!isFiniteScreenVertex(screen)) {
            ++counts.primitivesNonFinite;
            continue;
        }
        out.push_back(screen);
    }
}

double eyeDepthOfCentre(const MeshInstance& instance, const Mat4d& worldToEye) {
    Vec3d lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3d hi = -lo;
    for (const ObjectSpaceVertex& v : instance.mesh->vertices) {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v.position[a]);
            hi[a] = std::max(hi[a], v.position[a]);
        }
    }
    Vec3d centre = instance.mesh->vertices.empty() ? Vec3d{} : (lo + hi) * 0.5;
    return transformPoint(worldToEye * instance.modelToWorld, centre).z;
}

}  // namespace

PipelineCounts& PipelineCounts::addFrontEnd(const PipelineCounts& o) {
    trianglesSubmitted += o.trianglesSubmitted;
    trianglesTriviallyAccepted += o.trianglesTriviallyAccepted;
    trianglesTriviallyRejected += o.trianglesTriviallyRejected;
    trianglesClipped += o.trianglesClipped;
    trianglesClippedAway += o.trianglesClippedAway;
    fanPieces += o.fanPieces;
    piecesBackFacing += o.piecesBackFacing;
    piecesDegenerate += o.piecesDegenerate;
    screenTrianglesDrawn += o.screenTrianglesDrawn;
    primitivesNonFinite += o.primitivesNonFinite;
    return *this;
}

std::vector<Light> defaultLights(const Camera& camera) {
    Light key;
    key.kind = Light::Kind::Directional;
    // Travelling from the upper left, behind the viewer, into the scene (eye space).
    key.direction = normalize(transformDirection(camera.cameraToWorld, Vec3d{0.45, -0.65, -0.6}));
    key.intensity = 0.85f;
    Light ambient;
    ambient.kind = Light::Kind::Ambient;
    ambient.intensity = 0.2f;
    return {key, ambient};
}

RenderResult renderScene(const Scene& scene, const RenderOptions& options) {
    if (options.memory) requireRenderMemory(scene, *options.memory);
    std::unique_ptr<RasterBackend> ownBackend;
    RasterBackend* backend = options.backend;
    if (!backend) {
        ownBackend = makeRasterBackend(options.backendKind);
        backend = ownBackend.get();
    }
    RenderResult result{
        Framebuffer(scene.width, scene.height, scene.samples, viewClearColor(options.view, scene.background)), {}, {}};

    const Viewport viewport{scene.width, scene.height};
    const Mat4d worldToEye = scene.camera.worldToEye();
    const Mat4d eyeToClip = scene.camera.projection(static_cast<double>(scene.width) / scene.height);
    bool metallicRoughnessDrawn = false;
    for (const MeshInstance& instance : scene.instances)
        metallicRoughnessDrawn |= shadingModelOf(instance.material, options) == ShadingModel::MetallicRoughness;
    metallicRoughnessDrawn &= viewShowsShading(options.view);
    const FrameLighting lighting = lightFrame(scene, options.lights, worldToEye, metallicRoughnessDrawn);
    if (scene.environmentBackground && scene.environment && options.lights != LightSelection::None &&
        options.view != DebugView::Overdraw) {
        drawEnvironmentBackground(*scene.environment, scene.camera, worldToEye, eyeToClip, result.framebuffer);
    }

    // Opaque and masked first in scene order, then blended from far to near.
    std::vector<const MeshInstance*> order;
    std::vector<std::pair<double, const MeshInstance*>> blended;
    for (const MeshInstance& instance : scene.instances) {
        if (!instance.mesh) continue;
        if (instance.material.alphaMode == AlphaMode::Blend) {
            // A NaN key would break the sort's ordering: such an instance sorts as if at the eye.
            const double depth = eyeDepthOfCentre(instance, worldToEye);
            blended.emplace_back(std::isnan(depth) ? 0.0 : depth, &instance);
        } else {
            order.push_back(&instance);
        }
    }
    std::stable_sort(blended.begin(), blended.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : blended) order.push_back(entry.second);

    PipelineObserver* observer = options.observer;
    if (observer) observer->onFrameBegin(scene, worldToEye, eyeToClip, viewport);
    ScreenTriangleList triangles;
    std::vector<TriangleStagesPiece> pieces;
    std::vector<ScreenLine> lines;
    std::vector<ScreenVertex> points;
    // A frame lets the back end hold opaque draws back and shade only what stays visible
    // (raster_backend.hpp); the shaders must then live until endFrame. With an observer every
    // draw completes before the next, so what it sees between draws is the framebuffer so far.
    FrameShaders shaders(lighting, scene.camera.kind == ProjectionKind::Orthographic, options.shading, options.view,
                         options.rawView);
    const bool asFrame = !observer && options.hideSurfaces;
    const bool stepwise = runsStepwiseFrontEnd(options);
    FusedFrontEnd fused;
    const WorldToEyeTransform toEye(worldToEye);
    const Mat4d toScreen = screenTransform(viewport);
    if (asFrame) backend->beginFrame(result.framebuffer);
    for (const MeshInstance* instance : order) {
        const Material& material = instance->material;
        DrawState state;
        state.shader = &shaders.shaderFor(material);
        state.textureLod = options.textureLod;
        state.measureTimes = options.measureTimes;
        if (material.alphaMode == AlphaMode::Blend) {
            state.blend = BlendMode::AlphaOver;
            state.depthWrite = false;
        }
        applyViewToDrawState(options.view, state);
        if (observer) observer->onInstanceBegin(static_cast<std::size_t>(instance - scene.instances.data()), *instance);
        const ObjectSpaceMesh& mesh = *instance->mesh;
        auto stageStart = StageClock::now();
        if (!stepwise && mesh.topology == Topology::Triangles) {
            fused.transformVertices(mesh, ObjectToWorldTransform(instance->modelToWorld, options.precision), toEye,
                                    eyeToClip, toScreen);
            if (options.measureTimes) result.times.vertexMs += millisecondsSince(stageStart);
            triangles.clear();
            stageStart = StageClock::now();
            fused.assembleTriangles(mesh, viewport, material.doubleSided, triangles, result.counts);
            if (options.measureTimes) result.times.clipMs += millisecondsSince(stageStart);
            result.counts.screenTrianglesDrawn += triangles.size();
            result.counts.raster += backend->drawTriangles(triangles, state, result.framebuffer);
            continue;  // no observer here: it would have asked for the stepwise front end
        }
        ClipSpaceMesh clip = vertexStages(*instance, worldToEye, eyeToClip, options.precision, observer);
        if (options.measureTimes) result.times.vertexMs += millisecondsSince(stageStart);
        switch (mesh.topology) {
            case Topology::Triangles:
                triangles.clear();
                stageStart = StageClock::now();
                triangleStages(mesh, clip, viewport, material.doubleSided, triangles, result.counts, observer, pieces);
                if (options.measureTimes) result.times.clipMs += millisecondsSince(stageStart);
                result.counts.screenTrianglesDrawn += triangles.size();
                result.counts.raster += backend->drawTriangles(triangles, state, result.framebuffer);
                break;
            case Topology::Lines:
                lines.clear();
                lineStages(mesh, clip, viewport, lines, result.counts, observer);
                result.counts.raster += backend->drawLines(lines, state, result.framebuffer);
                break;
            case Topology::Points:
                points.clear();
                pointStages(mesh, clip, viewport, points, result.counts, observer);
                result.counts.raster += backend->drawPoints(points, state, result.framebuffer);
                break;
        }
        if (observer) observer->onInstanceEnd(static_cast<std::size_t>(instance - scene.instances.data()));
    }
    if (asFrame) result.counts.raster += backend->endFrame(result.framebuffer);
    if (!options.rawView) finishView(options.view, result.framebuffer, scene.background);
    if (observer) observer->onFrameEnd(result.framebuffer);
    return result;
}

}  // namespace rasterpipe
