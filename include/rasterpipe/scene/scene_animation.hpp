// What moves in a scene over time: the interface both loaders' animations implement (glTF
// animations with skins and morph targets, src/gltf/gltf_animator.cpp; JSON keyframe
// tracks, src/scene/json_animation.cpp), so that render, trace, stages and animate can pose
// any scene at a time T the same way.
//
// A SceneAnimation is built once by the loader and knows the scene's instances and camera by
// their index in Scene::instances; pose() overwrites what it animates (model TMs, deformed
// meshes, the camera) and leaves everything else (image size, lights, materials) alone.
// Does not implement: lights that move (their positions stay as loaded).
#pragma once

namespace rasterpipe {

struct Scene;

class SceneAnimation {
public:
    virtual ~SceneAnimation() = default;
    // The time, in seconds, of the last key of any track played; frames run from 0 to this.
    virtual double endTime() const = 0;
    // Poses `scene` — the scene this animation was loaded with, or a copy — at `time`
    // seconds; times outside the keys clamp to the first or last key.
    virtual void pose(Scene& scene, double time) const = 0;
};

}  // namespace rasterpipe
