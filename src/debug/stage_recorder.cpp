#include <rasterpipe/debug/stage_recorder.hpp>

#include <rasterpipe/debug/trace_format.hpp>

#include "json_values.hpp"

namespace rasterpipe::debug {

void StageRecorder::onFrameBegin(const Scene& scene, const Mat4d& worldToEye, const Mat4d& eyeToClip, const Viewport&) {
    recording_ = StageRecording{};
    recording_.width = scene.width;
    recording_.height = scene.height;
    recording_.worldToEye = worldToEye;
    recording_.eyeToClip = eyeToClip;
}

void StageRecorder::onInstanceBegin(std::size_t instanceIndex, const MeshInstance& instance) {
    RecordedInstance r;
    r.index = instanceIndex;
    r.name = instance.name;
    r.mesh = instance.mesh;
    r.modelToWorld = instance.modelToWorld;
    r.material = instance.material;
    recording_.instances.push_back(std::move(r));
}

void StageRecorder::onVertexStages(const WorldSpaceMesh& world, const EyeSpaceMesh& eye, const ClipSpaceMesh& clip) {
    RecordedInstance& r = recording_.instances.back();
    r.world = world;
    r.eye = eye;
    r.clip = clip;
}

void StageRecorder::onTriangleClipped(std::uint32_t triangleIndex, const ClipSpaceTriangle& triangle,
                                      const ClippedPolygon& clipped) {
    RecordedTriangle t;
    t.index = triangleIndex;
    t.clip = triangle;
    t.clipped = clipped;
    recording_.instances.back().triangles.push_back(std::move(t));
}

void StageRecorder::onTriangleProjected(std::uint32_t, const NdcPolygon& ndc, const ScreenPolygon& screen) {
    RecordedTriangle& t = recording_.instances.back().triangles.back();
    t.projected = true;
    t.ndc = ndc;
    t.screen = screen;
}

void StageRecorder::onScreenTriangle(int pieceIndex, const ScreenTriangle& triangle, Facing facing, bool culled) {
    recording_.instances.back().triangles.back().pieces.push_back({pieceIndex, triangle, facing, culled});
}

void StageRecorder::onLineClipped(std::uint32_t lineIndex, const ClipSpaceLine& line, const ClippedLine& clipped) {
    recording_.instances.back().lines.push_back({lineIndex, line, clipped});
}

std::string formatStageDataJson(const StageRecording& recording, const std::string& sceneName) {
    using json = nlohmann::ordered_json;
    json instances = json::array();
    for (const RecordedInstance& r : recording.instances) {
        json vertices = json::array();
        for (std::size_t i = 0; i < r.clip.vertices.size(); ++i) {
            const Vec4d& clip = r.clip.vertices[i].position;
            std::uint8_t outcode = computeOutcode(clip);
            vertices.push_back({{"object", jsonVec(r.mesh->vertices[i].position)},
                                {"world", jsonVec(r.world.vertices[i].position)},
                                {"eye", jsonVec(r.eye.vertices[i].position)},
                                {"clip", jsonVec(clip)},
                                {"outcode", outcode},
                                {"outside", jsonPlaneNames(outcode)}});
        }
        json triangles = json::array();
        for (const RecordedTriangle& t : r.triangles) {
            json clipped = json::array();
            for (int i = 0; i < t.clipped.count; ++i) {
                const ClippedVertex& v = t.clipped.vertices[static_cast<std::size_t>(i)];
                clipped.push_back({{"clip", jsonVec(v.vertex.position)},
                                   {"weights", jsonVec(v.weights)},
                                   {"created_by_plane", v.createdByPlane < 0 ? json(nullptr) : json(frustumPlaneName(v.createdByPlane))}});
            }
            json tj = {{"triangle", t.index},
                       {"mesh_vertices", {r.mesh->indices[t.index * 3], r.mesh->indices[t.index * 3 + 1], r.mesh->indices[t.index * 3 + 2]}},
                       {"trivially_accepted", t.clipped.triviallyAccepted},
                       {"trivially_rejected", t.clipped.triviallyRejected},
                       {"planes_cut", jsonPlaneNames(t.clipped.planesCut)},
                       {"clipped", clipped}};
            if (t.projected) {
                json ndc = json::array(), screen = json::array(), pieces = json::array();
                for (int i = 0; i < t.ndc.count; ++i) ndc.push_back(jsonVec(t.ndc.vertices[static_cast<std::size_t>(i)].ndc));
                for (int i = 0; i < t.screen.count; ++i) {
                    const ScreenVertex& v = t.screen.vertices[static_cast<std::size_t>(i)];
                    screen.push_back({{"position", jsonVec(v.position)}, {"depth", jsonNumber(v.depth)}, {"inverse_w", jsonNumber(v.inverseW)}});
                }
                for (const RecordedPiece& p : t.pieces) {
                    pieces.push_back({{"polygon_vertices", {0, p.pieceIndex + 1, p.pieceIndex + 2}},
                                      {"facing", facingName(p.facing)},
                                      {"culled", p.culled}});
                }
                tj["ndc"] = ndc;
                tj["screen"] = screen;
                tj["pieces"] = pieces;
            }
            triangles.push_back(std::move(tj));
        }
        json lines = json::array();
        for (const RecordedLine& l : r.lines) {
            lines.push_back({{"line", l.index},
                             {"visible", l.clipped.visible},
                             {"t0", jsonNumber(l.clipped.t0)},
                             {"t1", jsonNumber(l.clipped.t1)}});
        }
        instances.push_back({{"instance", r.index},
                             {"name", r.name},
                             {"topology", r.mesh->topology == Topology::Triangles ? "triangles"
                                          : r.mesh->topology == Topology::Lines ? "lines" : "points"},
                             {"model_to_world", jsonMatrix(r.modelToWorld)},
                             {"mirrored", r.world.mirrored},
                             {"vertices", vertices},
                             {"triangles", triangles},
                             {"lines", lines}});
    }
    json j = {{"scene", sceneName},
              {"width", recording.width},
              {"height", recording.height},
              {"world_to_eye", jsonMatrix(recording.worldToEye)},
              {"eye_to_clip", jsonMatrix(recording.eyeToClip)},
              {"stages", {"object", "world", "eye", "clip", "clipped", "ndc", "screen"}},
              {"instances", instances}};
    return j.dump(1) + "\n";
}

}  // namespace rasterpipe::debug
