// A keyframe sampler exactly as glTF 2.0 defines animation samplers (§3.11 "Animations" and
// Appendix C "Animation Sampler Interpolation Modes"), on vectors of any width.
//
// Implements sampleKeyframes for:
//  * STEP: the value of the last key at or before t.
//  * LINEAR: (1 − u) vₖ + u vₖ₊₁ with u = (t − tₖ) / (tₖ₊₁ − tₖ); for rotations (unit
//    quaternions, glTF order x, y, z, w) spherical linear interpolation along the shorter arc
//    (Appendix C: "slerp ... if dot < 0 then b = −b").
//  * CUBICSPLINE: each key holds in-tangent aₖ, value vₖ, out-tangent bₖ; on [tₖ, tₖ₊₁] with
//    tᵈ = tₖ₊₁ − tₖ the cubic Hermite spline
//        p(u) = (2u³ − 3u² + 1) vₖ + (u³ − 2u² + u) tᵈ bₖ + (−2u³ + 3u²) vₖ₊₁ + (u³ − u²) tᵈ aₖ₊₁;
//    a rotation is normalized afterwards (Appendix C).
// Before the first key and after the last the sampler holds the first and last value
// (§3.11: "clamped to the first or last keyframe"), for every mode.
// Does not implement: reading the accessors (src/gltf/gltf_animation.cpp does, with checks).
#pragma once

#include <cstddef>
#include <vector>

namespace rasterpipe {

enum class KeyframeInterpolation { Step, Linear, CubicSpline };

struct KeyframeSampler {
    KeyframeInterpolation interpolation = KeyframeInterpolation::Linear;
    std::vector<double> times;   // strictly increasing (the loader checks it)
    std::size_t width = 1;       // numbers per value: 3 translation/scale, 4 rotation, N weights
    // STEP/LINEAR: times.size() × width; CUBICSPLINE: times.size() × 3 × width, per key
    // in-tangent, value, out-tangent.
    std::vector<double> values;
    bool isRotation = false;     // LINEAR → slerp, CUBICSPLINE → normalized

    double startTime() const { return times.front(); }
    double endTime() const { return times.back(); }
};

// Writes `sampler.width` numbers to `out`.
void sampleKeyframes(const KeyframeSampler& sampler, double time, double* out);

}  // namespace rasterpipe
