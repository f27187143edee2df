// Recording every stage of a whole render, for `rasterpipe stages`: the pictures of each
// space (stage_pictures.hpp) and the JSON file of every stage's vertex data are drawn from
// what the real renderScene produced, through the PipelineObserver hook.
//
// Implements: per instance, the world, eye and clip meshes; per triangle, its clip-space
// input, the clipped polygon, NDC and screen polygons and the fan pieces with facing and
// culling; per line, its clipped segment. Does not implement: per-pixel data (that is the
// tracer's job, pipeline_tracer.hpp). Memory is a few kilobytes per triangle: meant for
// the small scenes one studies stage by stage.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <rasterpipe/pipeline/pipeline_observer.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe::debug {

struct RecordedPiece {
    int pieceIndex = 0;
    ScreenTriangle triangle;
    Facing facing = Facing::Front;
    bool culled = false;
};

struct RecordedTriangle {
    std::uint32_t index = 0;
    ClipSpaceTriangle clip;
    ClippedPolygon clipped;
    bool projected = false;
    NdcPolygon ndc;
    ScreenPolygon screen;
    std::vector<RecordedPiece> pieces;
};

struct RecordedLine {
    std::uint32_t index = 0;
    ClipSpaceLine clip;
    ClippedLine clipped;
};

struct RecordedInstance {
    std::size_t index = 0;  // in Scene::instances
    std::string name;
    std::shared_ptr<const ObjectSpaceMesh> mesh;
    Mat4d modelToWorld;
    Material material;
    WorldSpaceMesh world;
    EyeSpaceMesh eye;
    ClipSpaceMesh clip;
    std::vector<RecordedTriangle> triangles;
    std::vector<RecordedLine> lines;
};

struct StageRecording {
    int width = 0, height = 0;
    Mat4d worldToEye, eyeToClip;
    std::vector<RecordedInstance> instances;  // in draw order
};

class StageRecorder final : public PipelineObserver {
public:
    void onFrameBegin(const Scene&, const Mat4d& worldToEye, const Mat4d& eyeToClip, const Viewport&) override;
    void onInstanceBegin(std::size_t instanceIndex, const MeshInstance&) override;
    void onVertexStages(const WorldSpaceMesh&, const EyeSpaceMesh&, const ClipSpaceMesh&) override;
    void onTriangleClipped(std::uint32_t triangleIndex, const ClipSpaceTriangle&, const ClippedPolygon&) override;
    void onTriangleProjected(std::uint32_t triangleIndex, const NdcPolygon&, const ScreenPolygon&) override;
    void onScreenTriangle(int pieceIndex, const ScreenTriangle&, Facing, bool culled) override;
    void onLineClipped(std::uint32_t lineIndex, const ClipSpaceLine&, const ClippedLine&) override;

    const StageRecording& recording() const { return recording_; }

private:
    StageRecording recording_;
};

// Every stage's vertex data as JSON (9 significant digits, like the traces).
std::string formatStageDataJson(const StageRecording& recording, const std::string& sceneName);

}  // namespace rasterpipe::debug
