// Curves through positions over time (Parent, ch. 3.1–3.2, "Interpolating values",
// "Controlling the motion of a point along a curve").
//
// Implements PositionCurve, a piecewise curve through keys (tᵢ, pᵢ) with strictly increasing
// times, in one of three kinds:
//  * Linear: p(t) = pᵢ + (pᵢ₊₁ − pᵢ) u, u = (t − tᵢ) / (tᵢ₊₁ − tᵢ). C⁰.
//  * CatmullRom: the cubic Hermite segment between pᵢ and pᵢ₊₁ with the Catmull-Rom tangents
//    mᵢ = (pᵢ₊₁ − pᵢ₋₁) / (tᵢ₊₁ − tᵢ₋₁) (per unit time; at the ends the one-sided difference),
//    scaled by the segment's length in time. C¹ in time even for unevenly spaced keys, and it
//    passes through every key.
//  * Bezier: piecewise cubic Bézier, 3n + 1 control points for n + 1 key times: segment i is
//    b₃ᵢ, b₃ᵢ₊₁, b₃ᵢ₊₂, b₃ᵢ₊₃ in u ∈ [0, 1], evaluated by de Casteljau. It passes through
//    b₃ᵢ; C¹ in time where b₃ᵢ₊₁ − b₃ᵢ and b₃ᵢ − b₃ᵢ₋₁ are in the ratio of the segments'
//    durations (the caller's choice).
// Outside [t₀, tₙ] the curve holds its end values (as glTF samplers do).
// Does not implement: arc-length parameterization (arc_length.hpp), easing (easing.hpp).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <rasterpipe/math/vec.hpp>

namespace rasterpipe {

enum class CurveKind { Linear, CatmullRom, Bezier };

// The name a JSON scene uses: "linear", "catmull-rom", "bezier".
const char* curveKindName(CurveKind kind);

class PositionCurve {
public:
    // For Linear and CatmullRom, `points` has one point per time; for Bezier 3 (n − 1) + 1
    // for n times. Throws std::invalid_argument on a count mismatch, fewer than one key, or
    // times that are not strictly increasing.
    PositionCurve(CurveKind kind, std::vector<double> times, std::vector<Vec3d> points);

    CurveKind kind() const { return kind_; }
    double startTime() const { return times_.front(); }
    double endTime() const { return times_.back(); }
    const std::vector<double>& times() const { return times_; }

    Vec3d position(double time) const;
    // dp/dt (per unit time); zero outside the keys' range.
    Vec3d velocity(double time) const;

private:
    // The segment holding `time` (clamped) and its local u ∈ [0, 1].
    std::size_t segmentAt(double time, double& u) const;
    // The four Bézier control points of segment i (for every kind: Hermite and linear
    // segments are written in Bézier form, so that one evaluator serves all three).
    void controlPoints(std::size_t segment, Vec3d out[4]) const;

    CurveKind kind_;
    std::vector<double> times_;
    std::vector<Vec3d> points_;
    std::vector<Vec3d> tangents_;  // CatmullRom: per key, per unit time
};

// de Casteljau on four points: the cubic Bézier at u ∈ [0, 1].
Vec3d cubicBezier(const Vec3d b[4], double u);
// Its derivative d/du: 3 × the quadratic Bézier of the differences.
Vec3d cubicBezierDerivative(const Vec3d b[4], double u);

}  // namespace rasterpipe
