// Keyframe tracks of JSON scenes (docs/scene-format.md, "Animation"): the "animation" key.
//
// A track moves one property of one object (by its "name") or of the camera, through keys
// ("times", "values") with an interpolation chosen per track:
//  * positions — object "translate" and "scale", camera "position" and "look_at":
//    step, linear, catmull-rom, bezier (animation/position_curve.hpp); "speed": "arc-length"
//    moves along the curve at constant speed (arc_length.hpp) from the first key's time to
//    the last's; "ease" (none, sine, constant-acceleration with "accelerate_until" and
//    "decelerate_from") shapes the progress in time on top (easing.hpp).
//  * orientations — object and camera "orientation", each value {"REPR": [numbers]} as in a
//    transform: step, fixed-angles (every key fixed-ORDER, one ORDER), euler-angles, axis-angle,
//    expmap (orientation/representation_lerp.hpp), nlerp, slerp, squad (C¹ through the keys;
//    interpolation.hpp, the keys taken as evenly spaced in its parameter); "ease" as above.
// An animated object's transform must be translate / orientation / scale (not a matrix or a
// look-at); the tracks replace those parts and keep the others. A camera with an
// orientation track ignores look_at.
// Does not implement: tracks in left-handed scenes (rejected), lights.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <rasterpipe/scene/json_reader.hpp>
#include <rasterpipe/scene/scene.hpp>

namespace rasterpipe {

// What parseJsonScene knows of one entry of "objects": its reader and where its instances
// went in Scene::instances (a glTF object makes several).
struct JsonObjectPlacement {
    JsonReader object;
    std::size_t firstInstance = 0;
    std::size_t instanceCount = 0;
};

// Reads root["animation"]; `scene` is the scene as loaded (at rest).
std::shared_ptr<const SceneAnimation> readJsonAnimation(const JsonReader& animation, const Scene& scene,
                                                        const std::vector<JsonObjectPlacement>& objects,
                                                        const JsonReader* camera, bool leftHanded);

}  // namespace rasterpipe
