// `--orient SPEC`: the model turned by an orientation of the orientation module
// (orientation/spec.hpp: matrix, quat, axis-angle, expmap, fixed-ORDER, euler-ORDER), about
// the centre of its world-space bounds (world_bounds.hpp), so that it turns in place and
// automatic framing still finds it where it was.
//
// Every mesh instance's model TM M becomes T(c) · R · T(−c) · M, c the bounds' centre before
// the turn: the same as turning the scene's root nodes, since every instance's TM is composed
// from its root (P' = R P, column vectors, docs/style.md).
// Does not turn: the camera (it looks at the turned model), the lights (they light the model
// from where they were, as a turntable in a studio does), the environment. A posed animation
// overwrites model TMs (scene_animation.hpp): orient after pose().
#pragma once

#include <string_view>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/mat4.hpp>

namespace rasterpipe {

struct Scene;  // scene.hpp

// The rotation of an --orient SPEC such as "euler-zyx:30,0,0" (degrees for angles). Throws
// InputError("", "--orient", problem) for a SPEC that orientation/spec.hpp refuses.
Mat3d parseOrientSpec(std::string_view spec);

// T(c) · R · T(−c), c the centre of the instances' bounds (the identity for a scene without
// geometry): computed on one pose, it can turn every pose of an animation the same way.
Mat4d turnAboutBoundsCentre(const Scene& scene, const Mat3d& rotation);
// Every instance's model TM M becomes turn · M.
void turnModel(Scene& scene, const Mat4d& turn);

// Both at once: turns every mesh instance of `scene` by `rotation` about the centre of the
// instances' bounds.
void orientModel(Scene& scene, const Mat3d& rotation);
// The same for a SPEC (parseOrientSpec).
void orientModel(Scene& scene, std::string_view spec);

}  // namespace rasterpipe
