// Linear interpolation in each orientation representation's own parameters (Parent, ch. 3.3,
// "Interpolating orientations"): the naive methods, kept so that their paths can be drawn
// and measured against slerp (tests/orientation/test_representation_lerp.cpp,
// scenes/animation/gimbal-lock-*.json).
//
// Implements:
//  * lerpEulerAngles: each Euler angle linearly (lerpFixedAngles is in interpolation.hpp).
//    Near gimbal lock the path swings far from the great arc.
//  * lerpAxisAngle: the angle linearly and the axis linearly then normalized. Between
//    different axes this is not the great arc either; with a common axis it is slerp.
//  * lerpExpmap: the rotation vector θA linearly. Exact for rotations about one axis and
//    smooth elsewhere, but not constant-speed nor the shortest arc in general.
//  * nlerp: quaternion lerp then normalize, along the shorter arc. It follows slerp's path
//    (the same great circle) at a non-constant speed, fastest in the middle of the arc.
// Does not implement: slerp and squad (interpolation.hpp).
#pragma once

#include <rasterpipe/orientation/axis_angle.hpp>
#include <rasterpipe/orientation/euler_angles.hpp>
#include <rasterpipe/orientation/exponential_map.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe {

// Both triples must use the same order (the caller checks: JSON tracks do).
template <typename T>
EulerAngles<T> lerpEulerAngles(const EulerAngles<T>& a, const EulerAngles<T>& b, T t) {
    return {a.order, a.angles + (b.angles - a.angles) * t};
}

// θ(t) = (1 − t) θa + t θb, A(t) = normalize((1 − t) Aa + t Ab). Opposite axes have no
// interpolated axis at t = ½; the first axis is kept there (the angle is the mean).
template <typename T>
AxisAngle<T> lerpAxisAngle(const AxisAngle<T>& a, const AxisAngle<T>& b, T t) {
    Vec3<T> axis = a.axis * (T(1) - t) + b.axis * t;
    T axisLength = vectorLength(axis);
    return {a.angle + (b.angle - a.angle) * t, axisLength > T(0) ? axis / axisLength : a.axis};
}

template <typename T>
Vec3<T> lerpExpmap(Vec3<T> a, Vec3<T> b, T t) {
    return a + (b - a) * t;
}

// normalize((1 − t) a + t b) with b flipped into a's hemisphere first.
template <typename T>
Quaternion<T> nlerp(const Quaternion<T>& from, const Quaternion<T>& to, T t) {
    Quaternion<T> a = unit(from), b = unit(to);
    if (dot(a, b) < T(0)) b = -b;
    return unit(a * (T(1) - t) + b * t);
}

}  // namespace rasterpipe
