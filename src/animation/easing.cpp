#include <rasterpipe/animation/easing.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rasterpipe {

double Easing::distance(double u) const {
    u = std::clamp(u, 0.0, 1.0);
    switch (kind) {
        case EaseKind::None: return u;
        case EaseKind::Sine: return (1 - std::cos(std::numbers::pi * u)) / 2;
        case EaseKind::ConstantAcceleration: {
            // Parent 3.2.3: v₀ = 2 / (1 + t₂ − t₁); distance = area under the speed curve.
            const double t1 = accelerateUntil, t2 = decelerateFrom;
            const double v0 = 2 / (1 + t2 - t1);
            if (u < t1) return v0 * u * u / (2 * t1);
            double atCruise = v0 * t1 / 2;
            if (u <= t2) return atCruise + v0 * (u - t1);
            double d = u - t2, decelerationTime = 1 - t2;
            return atCruise + v0 * (t2 - t1) + v0 * d - v0 * d * d / (2 * decelerationTime);
        }
    }
    return u;
}

double Easing::speed(double u) const {
    u = std::clamp(u, 0.0, 1.0);
    switch (kind) {
        case EaseKind::None: return 1;
        case EaseKind::Sine: return std::numbers::pi / 2 * std::sin(std::numbers::pi * u);
        case EaseKind::ConstantAcceleration: {
            const double t1 = accelerateUntil, t2 = decelerateFrom;
            const double v0 = 2 / (1 + t2 - t1);
            if (u < t1) return v0 * u / t1;
            if (u <= t2) return v0;
            return v0 * (1 - (u - t2) / (1 - t2));
        }
    }
    return 1;
}

}  // namespace rasterpipe
