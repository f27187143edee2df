// Gimbal lock of fixed and Euler angles (Parent, ch. 2, "Gimbal Lock": "(0 90 0) …
// What do these epsilon rotations do? (0 ± ε, 90, 0), (0, 90 ± ε, 0), (0, 90, 0 ± ε)").
//
// A triple's three angles each rotate about an axis; a small change of angle i turns the
// orientation about the world-frame axis wᵢ (the "angular velocity" of that angle). The
// triple can reach every nearby orientation exactly when w₁, w₂, w₃ are independent;
// det[w₁ w₂ w₃] is ±cos β (three-axis orders) or ±sin β (repeated-axis orders). At lock it
// is 0 and w₁ = ±w₃: the first and third angles turn about the same axis, only their sum
// (w₁ = w₃) or difference (w₁ = −w₃) matters, and one degree of freedom is lost. In the
// notes' example, fixed-xyz (0 ± ε, 90, 0) and (0, 90, 0 ± ε) both turn about the world z
// axis (in opposite senses) while (0, 90 ± ε, 0) turns about y: no ε moves the orientation
// about the world x axis.
// Implements: analyzeGimbalLock for fixed and Euler triples, and a one-line description.
// Does not implement: avoiding lock (use quaternions: interpolation.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/euler_angles.hpp>
#include <rasterpipe/orientation/fixed_angles.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

namespace rasterpipe {

// Default "near lock" distance for warnings: within 5° of lock the first and third axes are
// less than 5° apart and the triple is badly conditioned (|det| < sin 5° ≈ 0.087).
inline constexpr double kNearGimbalLockDegrees = 5.0;
// "At lock": within this distance. 1e-9° is far below any user-typed angle's meaning and far
// above rounding (8e-13° in double).
inline constexpr double kAtGimbalLockDegrees = 1e-9;

template <typename T>
struct GimbalLockReport {
    // World-frame axis each angle turns about, in the order the angles are written.
    Vec3<T> angleAxes[3];
    // det[w₁ w₂ w₃]: ±1 far from lock, 0 at lock.
    T conditioning = 0;
    // Angular distance of the middle angle from the nearest lock value, in degrees.
    T degreesFromLock = 0;
    bool atLock = false;    // degreesFromLock ≤ kAtGimbalLockDegrees
    bool nearLock = false;  // degreesFromLock ≤ the caller's near threshold
    // At (or near) lock the first and third angles collapse into one degree of freedom:
    // their sum when they turn the same way (w₁ · w₃ > 0), else their difference.
    bool sumMatters = false;
};

namespace orientation_detail {

template <typename T>
GimbalLockReport<T> gimbalLockReport(const Vec3<T> (&axes)[3], bool repeatsAxis, T middleAngle,
                                     T nearDegrees) {
    GimbalLockReport<T> report;
    for (int i = 0; i < 3; ++i) report.angleAxes[i] = axes[i];
    report.conditioning = dot(axes[0], cross(axes[1], axes[2]));
    // Distance to lock: asin(|cos β|) or asin(|sin β|), computed without cancellation.
    T distance = repeatsAxis ? std::abs(std::sin(middleAngle)) : std::abs(std::cos(middleAngle));
    report.degreesFromLock = degrees(std::asin(std::min(distance, T(1))));
    report.atLock = report.degreesFromLock <= T(kAtGimbalLockDegrees);
    report.nearLock = report.degreesFromLock <= nearDegrees;
    report.sumMatters = dot(axes[0], axes[2]) > T(0);
    return report;
}

template <typename T>
Vec3<T> unitAxis(int axis) {
    Vec3<T> v{};
    v[static_cast<std::size_t>(axis)] = T(1);
    return v;
}

}  // namespace orientation_detail

// Euler (i, j, k)(a, b, c), R = R_i(a) R_j(b) R_k(c): w_a = e_i, w_b = R_i(a) e_j,
// w_c = R_i(a) R_j(b) e_k (each later rotation is about an axis the earlier ones turned).
template <typename T>
GimbalLockReport<T> analyzeGimbalLock(const EulerAngles<T>& e, T nearDegrees = T(kNearGimbalLockDegrees)) {
    using orientation_detail::unitAxis;
    Mat3<T> first = axisRotation(e.order.first, e.angles.x);
    Mat3<T> firstTwo = first * axisRotation(e.order.second, e.angles.y);
    Vec3<T> axes[3] = {unitAxis<T>(e.order.first), first * unitAxis<T>(e.order.second),
                       firstTwo * unitAxis<T>(e.order.third)};
    return orientation_detail::gimbalLockReport(axes, e.order.repeatsAxis(), e.angles.y, nearDegrees);
}

// Fixed (i, j, k)(a, b, c), R = R_k(c) R_j(b) R_i(a): w_a = R_k(c) R_j(b) e_i,
// w_b = R_k(c) e_j, w_c = e_k (global axes, carried by the rotations applied after them).
template <typename T>
GimbalLockReport<T> analyzeGimbalLock(const FixedAngles<T>& f, T nearDegrees = T(kNearGimbalLockDegrees)) {
    using orientation_detail::unitAxis;
    Mat3<T> last = axisRotation(f.order.third, f.angles.z);
    Mat3<T> lastTwo = last * axisRotation(f.order.second, f.angles.y);
    Vec3<T> axes[3] = {lastTwo * unitAxis<T>(f.order.first), last * unitAxis<T>(f.order.second),
                       unitAxis<T>(f.order.third)};
    return orientation_detail::gimbalLockReport(axes, f.order.repeatsAxis(), f.angles.y, nearDegrees);
}

// "fixed-xyz (0, 90, 0) is at gimbal lock: the 1st and 3rd angles both turn about the
// world axis (0, 0, 1), so only their difference matters; no small change of angle turns
// the orientation about (1, 0, 0)." `name` is the representation's name (fixed-xyz …).
std::string describeGimbalLock(const GimbalLockReport<double>& report, const std::string& name,
                               Vec3d anglesDegrees);

}  // namespace rasterpipe
