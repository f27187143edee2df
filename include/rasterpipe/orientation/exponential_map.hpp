// The exponential map: a rotation as the 3-vector r = θ A, "a 3-tuple version of
// quaternions" (Parent, ch. 2, "Orientation Representation").
//
// exp(r) = [cos(θ/2), (sin(θ/2) / θ) r] and log(q) = (2 atan2(‖v‖, s) / ‖v‖) v, each
// written so that it is exact to rounding near θ = 0 (Taylor series of sin(θ/2)/θ and of
// atan(x)/x instead of 0/0) and near θ = π (atan2 instead of acos; the quaternion is taken in
// the s ≥ 0 hemisphere first, so ‖log q‖ ≤ π). Also the quaternion exp and log used by squad.
// Implements: expmap ↔ quaternion, quaternion exp of a pure quaternion, quaternion log.
// Does not implement: expmap ↔ matrix (conversions.hpp, via the quaternion).
#pragma once

#include <cmath>
#include <limits>
#include <numbers>

#include <rasterpipe/math/vec.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe {

namespace orientation_detail {
// Below this |x| the series are used. With three terms their truncation errors are x⁶/5040
// (sinc) and x⁶/7 (atan(x)/x), at most 1.5e-19 at x = 1e-3: under half an ulp of double.
inline constexpr double kSeriesThreshold = 1e-3;

// sin(x)/x.
template <typename T>
T sinc(T x) {
    if (std::abs(x) < T(kSeriesThreshold)) {
        T x2 = x * x;
        return T(1) - x2 / T(6) + x2 * x2 / T(120);
    }
    return std::sin(x) / x;
}

// atan(x)/x for small x ≥ 0 (callers pass x below the threshold only).
template <typename T>
T atanOverX(T x) {
    T x2 = x * x;
    return T(1) - x2 / T(3) + x2 * x2 / T(5);
}
}  // namespace orientation_detail

// exp of the rotation vector r = θ A: the unit quaternion [cos(θ/2), sin(θ/2) A].
template <typename T>
Quaternion<T> expmapToQuaternion(Vec3<T> rotationVector) {
    T theta = vectorLength(rotationVector);
    T half = theta / T(2);
    // sin(θ/2) A = (sin(θ/2)/θ) r = ½ sinc(θ/2) r.
    return unit(Quaternion<T>{std::cos(half), rotationVector * (orientation_detail::sinc(half) / T(2))});
}

// log of a rotation: r = θ A with θ ∈ [0, π]. The sign of q is made canonical first
// (quaternion.hpp), so both ±q give the same r and a 180° rotation gives the axis whose
// first non-zero component is positive.
template <typename T>
Vec3<T> quaternionToExpmap(const Quaternion<T>& q) {
    Quaternion<T> c = canonicalQuaternion(q);
    T normOfV = vectorLength(c.v);
    if (!(normOfV > T(0))) return {T(0), T(0), T(0)};
    T factor;  // θ / ‖v‖
    if (normOfV < T(orientation_detail::kSeriesThreshold) * c.s) {
        // θ/‖v‖ = (2/s) atan(x)/x with x = ‖v‖/s small: atan(x)/x = 1 − x²/3 + x⁴/5.
        factor = T(2) / c.s * orientation_detail::atanOverX(normOfV / c.s);
    } else {
        factor = T(2) * std::atan2(normOfV, c.s) / normOfV;
    }
    Vec3<T> r = c.v * factor;
    // At θ = π the product can round to a norm one ulp above π; the contract is ‖r‖ ≤ π.
    constexpr T kPi = std::numbers::pi_v<T>;
    for (int nudge = 0; nudge < 4 && vectorLength(r) > kPi; ++nudge) r = r * (T(1) - std::numeric_limits<T>::epsilon());
    return r;
}

// exp of a pure quaternion [0, w]: [cos ‖w‖, sin ‖w‖ ŵ] (squad's exp; note the half
// angle: quaternionExp([0, r/2]) = expmapToQuaternion(r)).
template <typename T>
Quaternion<T> quaternionExp(const Quaternion<T>& pure) {
    T angle = vectorLength(pure.v);
    return {std::cos(angle), pure.v * orientation_detail::sinc(angle)};
}

// log of a unit quaternion: [0, φ v̂] with φ = atan2(‖v‖, s) ∈ [0, π]. Unlike
// quaternionToExpmap it keeps the sign of q (squad needs the branch it is given). The
// quaternion −1 has no unique log; it returns [0, (π 0 0)].
template <typename T>
Quaternion<T> quaternionLog(const Quaternion<T>& q) {
    Quaternion<T> u = unit(q);
    T normOfV = vectorLength(u.v);
    if (!(normOfV > T(0))) {
        return {T(0), {u.s < T(0) ? std::numbers::pi_v<T> : T(0), T(0), T(0)}};
    }
    T phi = std::atan2(normOfV, u.s);
    T factor = u.s > T(0) && normOfV < T(orientation_detail::kSeriesThreshold) * u.s
                   ? T(1) / u.s * orientation_detail::atanOverX(normOfV / u.s)
                   : phi / normOfV;
    return {T(0), u.v * factor};
}

}  // namespace rasterpipe
