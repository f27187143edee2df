// Euler angles: rotations about the local (rotated) axes, in any of the twelve orders
// (Parent, ch. 2, "Euler Angles"): euler-xyz (α, β, γ) is P' = Rx(α) Ry(β) Rz(γ) P — first
// rotate about x, then about the rotated y, then about the twice-rotated z.
//
// Implements: Euler angles → RM and quaternion, and the extraction RM → Euler angles in the
// canonical ranges with the gimbal-lock rule below. fixed_angles.hpp reuses the extraction
// (fixed angles are Euler angles in reverse order).
//
// Canonical ranges (radians here; the CLI prints degrees): the middle angle in [−π/2, π/2]
// for the six three-axis orders and in [0, π] for the six repeated-axis orders; the first
// and third in (−π, π].
//
// Gimbal-lock rule: when the middle angle is at lock (cos β = 0 for three-axis orders,
// sin β = 0 for repeated-axis orders; numerically |cos β| or |sin β| below kGimbalLockSine),
// the first and third axes coincide and only a sum or difference of their angles is
// determined. The first Euler angle (= the last fixed angle) is then set to 0 and the
// third carries the whole rotation. Away from lock nothing is thresholded: the first angle
// comes from atan2 of two entries, and the third is computed from the matrix with the first
// rotation already removed, so the angles reproduce the matrix to rounding even when the
// first angle itself is ill-conditioned, 1e-7° from lock (tested).
//
// How: for order (i, j, k) the proper permutation P = [e_i, e_j, ±e_k] (sign making
// det P = +1) turns R_i(a) R_j(b) R_k(c) into P Rx(a) Ry(b) Rz(±c) Pᵀ and R_i(a) R_j(b) R_i(c)
// into P Rx(a) Ry(b) Rx(c) Pᵀ, so two extractions (xyz and xyx) serve all twelve orders.
// Does not implement: gimbal-lock diagnosis (gimbal_lock.hpp).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/axis_order.hpp>
#include <rasterpipe/orientation/quaternion.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

namespace rasterpipe {

template <typename T>
struct EulerAngles {
    AxisOrder order;
    Vec3<T> angles{};  // radians, in the order written: (α, β, γ)
};

using EulerAnglesf = EulerAngles<float>;
using EulerAnglesd = EulerAngles<double>;

// Below this |cos β| (|sin β| for repeated-axis orders) the triple is treated as exactly at
// gimbal lock by the extraction: 64 ulps of 1, i.e. 1.4e-14 in double (8e-13°) and 7.6e-6 in
// float. A matrix built from an exact 90° has |cos β| = 6e-17, one built 1e-7° from lock
// has 1.7e-9: the first is locked, the second is extracted genuinely.
template <typename T>
inline constexpr T kGimbalLockSine = T(64) * std::numeric_limits<T>::epsilon();

namespace orientation_detail {

// Wraps an angle from [−π, π] into (−π, π].
template <typename T>
T wrapHalfOpen(T angle) {
    constexpr T kPi = std::numbers::pi_v<T>;
    if (angle <= -kPi) angle += T(2) * kPi;
    if (angle > kPi) angle -= T(2) * kPi;
    return angle + T(0);  // no −0
}

constexpr bool isEvenPermutation(int i, int j, int k) {
    return (i == 0 && j == 1 && k == 2) || (i == 1 && j == 2 && k == 0) || (i == 2 && j == 0 && k == 1);
}

}  // namespace orientation_detail

// R = R_first(α) R_second(β) R_third(γ).
template <typename T>
Mat3<T> eulerAnglesToMatrix(const EulerAngles<T>& e) {
    return axisRotation(e.order.first, e.angles.x) * axisRotation(e.order.second, e.angles.y) *
           axisRotation(e.order.third, e.angles.z);
}

// The same, angles in degrees, exact at multiples of 90° (degree_trig.hpp).
template <typename T>
Mat3<T> eulerAnglesDegreesToMatrix(AxisOrder order, Vec3<T> anglesDegrees) {
    return axisRotation(order.first, cosSinDegrees(anglesDegrees.x)) *
           axisRotation(order.second, cosSinDegrees(anglesDegrees.y)) *
           axisRotation(order.third, cosSinDegrees(anglesDegrees.z));
}

// The quaternion of a rotation by `cs` = (cos(θ/2), sin(θ/2)) about coordinate axis `axis`.
template <typename T>
Quaternion<T> axisQuaternion(int axis, CosSin<T> halfAngle) {
    Vec3<T> v{};
    v[static_cast<std::size_t>(axis)] = halfAngle.sin;
    return {halfAngle.cos, v};
}

// q = q_first(α) q_second(β) q_third(γ), by quaternion products (no matrix in between).
template <typename T>
Quaternion<T> eulerAnglesToQuaternion(const EulerAngles<T>& e) {
    auto half = [](T angle) { return CosSin<T>{std::cos(angle / T(2)), std::sin(angle / T(2))}; };
    return axisQuaternion(e.order.first, half(e.angles.x)) * axisQuaternion(e.order.second, half(e.angles.y)) *
           axisQuaternion(e.order.third, half(e.angles.z));
}

template <typename T>
Quaternion<T> eulerAnglesDegreesToQuaternion(AxisOrder order, Vec3<T> anglesDegrees) {
    return axisQuaternion(order.first, cosSinDegrees(anglesDegrees.x / T(2))) *
           axisQuaternion(order.second, cosSinDegrees(anglesDegrees.y / T(2))) *
           axisQuaternion(order.third, cosSinDegrees(anglesDegrees.z / T(2)));
}

// RM → Euler angles in `order`, canonical ranges and gimbal-lock rule as described above.
// `m` must be a rotation (orthonormal, det +1).
template <typename T>
EulerAngles<T> matrixToEulerAngles(const Mat3<T>& m, AxisOrder order) {
    using orientation_detail::wrapHalfOpen;
    const int i = order.first, j = order.second, k = 3 - order.first - order.second;
    const int perm[3] = {i, j, k};
    const T sign[3] = {T(1), T(1), orientation_detail::isEvenPermutation(i, j, k) ? T(1) : T(-1)};
    // n(r, c) = (Pᵀ M P)(r, c).
    auto n = [&](int r, int c) { return sign[r] * sign[c] * m(perm[r], perm[c]); };
    T a, b, c;
    if (!order.repeatsAxis()) {
        // N = Rx(a) Ry(b) Rz(c'): row 0 = (cb cc', −cb sc', sb), column 2 = (sb, −sa cb, ca cb).
        T cosB = std::hypot(n(0, 0), n(0, 1));
        b = std::atan2(n(0, 2), cosB);
        a = cosB > kGimbalLockSine<T> ? std::atan2(-n(1, 2), n(2, 2)) : T(0);
        // Rx(a)ᵀ N = Ry(b) Rz(c') has row 1 = (sc', cc', 0).
        T ca = std::cos(a), sa = std::sin(a);
        c = std::atan2(ca * n(1, 0) + sa * n(2, 0), ca * n(1, 1) + sa * n(2, 1)) * sign[2];
    } else {
        // N = Rx(a) Ry(b) Rx(c): row 0 = (cb, sb sc, sb cc), column 0 = (cb, sa sb, −ca sb).
        T sinB = std::hypot(n(0, 1), n(0, 2));
        b = std::atan2(sinB, n(0, 0));
        a = sinB > kGimbalLockSine<T> ? std::atan2(n(1, 0), -n(2, 0)) : T(0);
        // Rx(a)ᵀ N = Ry(b) Rx(c) has row 1 = (0, cc, −sc).
        T ca = std::cos(a), sa = std::sin(a);
        c = std::atan2(-(ca * n(1, 2) + sa * n(2, 2)), ca * n(1, 1) + sa * n(2, 1));
    }
    return {order, {wrapHalfOpen(a), b + T(0), wrapHalfOpen(c)}};
}

}  // namespace rasterpipe
