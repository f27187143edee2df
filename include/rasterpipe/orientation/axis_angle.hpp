// Axis-angle [θ, A] (Parent, ch. 2, "Axis - Angle", "Axis-angle to rotation matrix").
//
// Implements: the axis-angle pair (angle in radians, unit axis), its rotation matrix by the
// notes' formula Rot(θ, A) = Â + cos θ (I − Â) + sin θ A* — in radians, or from a
// cosine/sine pair so that degrees are exact at multiples of 90° — and the axis-angle of a
// unit quaternion by θ = 2 atan2(‖v‖, s) (not the slide's 2 cos⁻¹(s), which has an
// infinite derivative at s = 1 and loses half the digits of small angles).
// Does not implement: the matrix → axis-angle path (conversions.hpp goes through the
// quaternion, the stable route).
#pragma once

#include <cmath>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/degree_trig.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe {

template <typename T>
struct AxisAngle {
    T angle = 0;                    // radians
    Vec3<T> axis{T(1), T(0), T(0)};  // unit length
};

using AxisAnglef = AxisAngle<float>;
using AxisAngled = AxisAngle<double>;

// Â = A Aᵀ, A* = the cross-product matrix of A, Rot = Â + cos θ (I − Â) + sin θ A*.
template <typename T>
Mat3<T> axisAngleToMatrix(Vec3<T> unitAxis, CosSin<T> cs) {
    Vec3<T> a = unitAxis;
    Mat3<T> aHat = Mat3<T>::fromRows({a.x * a.x, a.x * a.y, a.x * a.z}, {a.y * a.x, a.y * a.y, a.y * a.z},
                                     {a.z * a.x, a.z * a.y, a.z * a.z});
    Mat3<T> aStar = Mat3<T>::fromRows({0, -a.z, a.y}, {a.z, 0, -a.x}, {-a.y, a.x, 0});
    return aHat + (Mat3<T>::identity() - aHat) * cs.cos + aStar * cs.sin;
}

template <typename T>
Mat3<T> axisAngleToMatrix(const AxisAngle<T>& aa) {
    return axisAngleToMatrix(aa.axis, CosSin<T>{std::cos(aa.angle), std::sin(aa.angle)});
}

template <typename T>
Quaternion<T> axisAngleToQuaternion(const AxisAngle<T>& aa) {
    return quaternionFromAxisAngle(aa.axis, aa.angle);
}

// Axis-angle of a (not necessarily unit, non-zero) quaternion, canonical: the quaternion is
// first put in canonical sign (s ≥ 0, quaternion.hpp), so θ ∈ [0, π] and a 180° rotation's
// axis has its first non-zero component positive. The identity has no axis; it returns
// [0, (1 0 0)].
template <typename T>
AxisAngle<T> quaternionToAxisAngle(const Quaternion<T>& q) {
    Quaternion<T> c = canonicalQuaternion(q);
    T normOfV = vectorLength(c.v);
    if (!(normOfV > T(0))) return {T(0), {T(1), T(0), T(0)}};
    return {T(2) * std::atan2(normOfV, c.s), c.v / normOfV};
}

}  // namespace rasterpipe
