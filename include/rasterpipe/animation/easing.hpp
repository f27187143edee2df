// Ease-in / ease-out: distance-time functions s = ease(u) on normalized time u ∈ [0, 1] to
// normalized distance s ∈ [0, 1], s(0) = 0, s(1) = 1 (Parent, ch. 3.2.3, "Ease-in/ease-out").
//
// Implements:
//  * None: s = u (constant speed).
//  * Sine: s = (1 − cos πu) / 2 — starts and stops at rest, fastest at u = ½ (speed π/2).
//  * ConstantAcceleration: accelerates uniformly on [0, t₁], cruises at v₀ on [t₁, t₂],
//    decelerates uniformly on [t₂, 1]; v₀ = 2 / (1 + t₂ − t₁) so that the distance is 1.
//    The speed is continuous (C¹ distance), the acceleration is piecewise constant.
// Each comes with its speed ds/du, which tests check against finite differences.
// Does not implement: the sinusoidal-with-cruise variant (Parent 3.2.3's second method).
#pragma once

namespace rasterpipe {

enum class EaseKind { None, Sine, ConstantAcceleration };

struct Easing {
    EaseKind kind = EaseKind::None;
    // ConstantAcceleration: where acceleration ends and deceleration begins,
    // 0 ≤ accelerateUntil ≤ decelerateFrom ≤ 1 (the JSON scene checks this).
    double accelerateUntil = 0.25;
    double decelerateFrom = 0.75;

    double distance(double u) const;  // s(u), u clamped to [0, 1]
    double speed(double u) const;     // ds/du
};

}  // namespace rasterpipe
