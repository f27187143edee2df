// Arc-length parameterization of a PositionCurve (Parent, ch. 3.2.1, "Computing arc
// length", and 3.2.2, "Speed control"): so that a point can move along the curve at a
// chosen speed instead of the speed the keys' timing happens to give.
//
// Implements ArcLengthTable: the arc length s(t) = ∫ ‖p'(τ)‖ dτ, tabulated on
// kArcLengthSubdivisions sub-intervals of each segment, each integrated by 5-point
// Gauss–Legendre quadrature (exact for polynomials of degree 9; ‖p'‖ of a cubic is smooth
// inside a segment, so the table is accurate to ~1e-10 of the length for ordinary curves);
// and its inverse t(s) by locating the sub-interval in the table and refining with Newton's
// method on ds/dt = ‖p'(t)‖, safeguarded by bisection (a cusp where p' = 0 cannot stall it).
// Does not implement: easing (easing.hpp composes with it: s = L · ease(u)).
#pragma once

#include <vector>

#include <rasterpipe/animation/position_curve.hpp>

namespace rasterpipe {

// Sub-intervals per curve segment in the table.
inline constexpr int kArcLengthSubdivisions = 32;

class ArcLengthTable {
public:
    explicit ArcLengthTable(const PositionCurve& curve);

    double totalLength() const { return lengths_.back(); }
    // s(t): arc length from the curve's start to time t (clamped to the keys' range).
    double lengthAt(double time) const;
    // t(s): the curve time at which the arc length from the start is s (clamped to [0, L]).
    double timeAtLength(double length) const;

private:
    const PositionCurve* curve_;
    std::vector<double> times_;    // table abscissae, increasing, first = start, last = end
    std::vector<double> lengths_;  // s at each abscissa
};

// ∫ₐᵇ ‖p'(t)‖ dt by 5-point Gauss–Legendre.
double arcLengthBetween(const PositionCurve& curve, double from, double to);

}  // namespace rasterpipe
