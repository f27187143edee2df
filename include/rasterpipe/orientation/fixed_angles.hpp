// Fixed angles: rotations about the global axes, in any of the twelve orders (Parent,
// ch. 2, "Fixed Angles"): fixed-xyz (α, β, γ) is P' = Rz(γ) Ry(β) Rx(α) P — first rotate
// about the global x, then the global y, then the global z.
//
// Fixed angles equal Euler angles in reverse order and vice versa: fixed-ORDER (α, β, γ) is
// euler-reverse(ORDER) (γ, β, α). Extraction therefore reuses matrixToEulerAngles, with its
// canonical ranges; its gimbal-lock rule (first Euler angle = 0) reads here as: at lock the
// LAST fixed angle γ is 0 and α carries the rotation, so fixed-xyz (0, 90, 0) and
// euler-zyx (0, 90, 0) are the same numbers.
// Implements: fixed angles ↔ Euler angles, → RM ("Making a RM from fixed angles"), →
// quaternion, RM → fixed angles ("Extracting fixed angles from a RM").
// Does not implement: gimbal-lock diagnosis (gimbal_lock.hpp).
#pragma once

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/axis_order.hpp>
#include <rasterpipe/orientation/euler_angles.hpp>
#include <rasterpipe/orientation/quaternion.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

namespace rasterpipe {

template <typename T>
struct FixedAngles {
    AxisOrder order;
    Vec3<T> angles{};  // radians, in the order written: (α, β, γ)
};

using FixedAnglesf = FixedAngles<float>;
using FixedAnglesd = FixedAngles<double>;

template <typename T>
EulerAngles<T> fixedToEulerAngles(const FixedAngles<T>& f) {
    return {f.order.reversed(), {f.angles.z, f.angles.y, f.angles.x}};
}

template <typename T>
FixedAngles<T> eulerToFixedAngles(const EulerAngles<T>& e) {
    return {e.order.reversed(), {e.angles.z, e.angles.y, e.angles.x}};
}

// R = R_third(γ) R_second(β) R_first(α): the notes' P' = Rz(γ) Ry(β) Rx(α) P for xyz. Built
// directly as that product (not via the Euler equivalence, which the tests then prove).
template <typename T>
Mat3<T> fixedAnglesToMatrix(const FixedAngles<T>& f) {
    return axisRotation(f.order.third, f.angles.z) * axisRotation(f.order.second, f.angles.y) *
           axisRotation(f.order.first, f.angles.x);
}

template <typename T>
Mat3<T> fixedAnglesDegreesToMatrix(AxisOrder order, Vec3<T> anglesDegrees) {
    return axisRotation(order.third, cosSinDegrees(anglesDegrees.z)) *
           axisRotation(order.second, cosSinDegrees(anglesDegrees.y)) *
           axisRotation(order.first, cosSinDegrees(anglesDegrees.x));
}

template <typename T>
Quaternion<T> fixedAnglesToQuaternion(const FixedAngles<T>& f) {
    return eulerAnglesToQuaternion(fixedToEulerAngles(f));
}

template <typename T>
Quaternion<T> fixedAnglesDegreesToQuaternion(AxisOrder order, Vec3<T> anglesDegrees) {
    return eulerAnglesDegreesToQuaternion(order.reversed(), Vec3<T>{anglesDegrees.z, anglesDegrees.y, anglesDegrees.x});
}

// RM → fixed angles in `order` (canonical ranges and lock rule: see the top of this file).
template <typename T>
FixedAngles<T> matrixToFixedAngles(const Mat3<T>& m, AxisOrder order) {
    return eulerToFixedAngles(matrixToEulerAngles(m, order.reversed()));
}

}  // namespace rasterpipe
