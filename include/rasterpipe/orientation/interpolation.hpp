// Interpolating orientations — the notes' last question, "How about smoothly (in both space
// and time) interpolate?" (Parent, ch. 2; the answer is Parent ch. 3.3 and Shoemake 1985).
//
// Implements:
//  * slerp(a, b, t): the great arc between two unit quaternions at constant angular speed,
//    by default along the shorter of the two arcs (b is replaced by −b when a · b < 0;
//    −b is the same rotation). The arc angle is 2 atan2(‖b − a‖, ‖b + a‖), accurate for
//    nearly equal and nearly opposite quaternions; below kSlerpLinearAngle it falls back to
//    normalized linear interpolation, which agrees with slerp to O(Ω³). t = 0 and t = 1 give
//    the (normalized) endpoints exactly.
//  * QuaternionSpline: squad (Shoemake's spherical quadrangle) through keyframes, C¹ in
//    time — the angular velocity is continuous across keyframes, which piecewise slerp's is
//    not.
//  * lerpFixedAngles: linear interpolation of fixed-angle triples, the naive method the
//    notes warn about ("Interpolating FA representations does not produce intuitive
//    rotation because of gimbal lock"); kept so the tests can show it is a different path.
// Does not implement: Bézier / de Casteljau quaternion curves (squad serves the same purpose);
// the other representations' linear interpolations (representation_lerp.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <rasterpipe/orientation/exponential_map.hpp>
#include <rasterpipe/orientation/fixed_angles.hpp>
#include <rasterpipe/orientation/quaternion.hpp>

namespace rasterpipe {

// Below this arc angle (radians) slerp uses normalized lerp: the two differ by less than
// Ω³/8 ≈ 1e-28, far below rounding.
inline constexpr double kSlerpLinearAngle = 1e-9;

template <typename T>
Quaternion<T> slerp(const Quaternion<T>& from, const Quaternion<T>& to, T t, bool shortestArc = true) {
    Quaternion<T> a = unit(from), b = unit(to);
    if (shortestArc && dot(a, b) < T(0)) b = -b;
    // Exact endpoints: the weights sin(Ω)/sin(Ω) and sin(0) would be 1 and 0 only to rounding.
    if (t == T(0)) return a;
    if (t == T(1)) return b;
    T arc = T(2) * std::atan2(length(b - a), length(b + a));  // angle between a and b in 4D
    // a + (b − a)·t rather than a·(1 − t) + b·t: for a = b it is a for every finite t, where
    // the other form cancels to 0 once 1 − t rounds to −t (t = 1e300: a NaN quaternion).
    if (arc < T(kSlerpLinearAngle)) return unit(a + (b - a) * t);
    T sinArc = std::sin(arc);
    return unit(a * (std::sin((T(1) - t) * arc) / sinArc) + b * (std::sin(t * arc) / sinArc));
}

// Squad through keyframes q₀ … qₙ₋₁ at uniform times 0, 1, …, n − 1. The keys are first put
// in one hemisphere (each qᵢ₊₁ flipped to have qᵢ · qᵢ₊₁ ≥ 0) so that every segment takes
// the short way. Inner control points (Shoemake):
//     sᵢ = qᵢ exp(−(log(qᵢ⁻¹ qᵢ₊₁) + log(qᵢ⁻¹ qᵢ₋₁)) / 4),  s₀ = q₀, sₙ₋₁ = qₙ₋₁,
// and squad(qᵢ, qᵢ₊₁, sᵢ, sᵢ₊₁, t) = slerp(slerp(qᵢ, qᵢ₊₁, t), slerp(sᵢ, sᵢ₊₁, t), 2t(1 − t)).
template <typename T>
class QuaternionSpline {
public:
    explicit QuaternionSpline(std::vector<Quaternion<T>> keys) : keys_(std::move(keys)) {
        if (keys_.empty()) throw std::invalid_argument("QuaternionSpline needs at least one key");
        for (auto& q : keys_) q = unit(q);
        for (std::size_t i = 1; i < keys_.size(); ++i)
            if (dot(keys_[i - 1], keys_[i]) < T(0)) keys_[i] = -keys_[i];
        controls_ = keys_;
        for (std::size_t i = 1; i + 1 < keys_.size(); ++i) {
            Quaternion<T> inv = inverse(keys_[i]);
            Quaternion<T> sum = quaternionLog(inv * keys_[i + 1]) + quaternionLog(inv * keys_[i - 1]);
            controls_[i] = unit(keys_[i] * quaternionExp(sum * T(-0.25)));
        }
    }

    const std::vector<Quaternion<T>>& keys() const { return keys_; }

    // The orientation at time `time` ∈ [0, n − 1] (clamped); key i is at time i.
    Quaternion<T> evaluate(T time) const {
        if (keys_.size() == 1) return keys_[0];
        T last = static_cast<T>(keys_.size() - 1);
        if (!(time > T(0))) time = T(0);
        if (time > last) time = last;
        std::size_t i = static_cast<std::size_t>(std::floor(time));
        if (i >= keys_.size() - 1) i = keys_.size() - 2;
        T t = time - static_cast<T>(i);
        Quaternion<T> onKeys = slerp(keys_[i], keys_[i + 1], t, false);
        Quaternion<T> onControls = slerp(controls_[i], controls_[i + 1], t, false);
        return slerp(onKeys, onControls, T(2) * t * (T(1) - t), false);
    }

private:
    std::vector<Quaternion<T>> keys_, controls_;
};

// The notes' naive method: interpolate each fixed angle linearly (same order required).
template <typename T>
FixedAngles<T> lerpFixedAngles(const FixedAngles<T>& a, const FixedAngles<T>& b, T t) {
    return {a.order, a.angles + (b.angles - a.angles) * t};
}

}  // namespace rasterpipe
