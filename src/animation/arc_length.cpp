#include <rasterpipe/animation/arc_length.hpp>

#include <algorithm>
#include <cmath>

namespace rasterpipe {

namespace {

// 5-point Gauss–Legendre nodes and weights on [−1, 1].
constexpr double kGaussNodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                   0.9061798459386640};
constexpr double kGaussWeights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                     0.2369268850561891, 0.2369268850561891};

// Newton steps in timeAtLength: each roughly doubles the correct digits; 20 is far more than
// the ~4 a smooth sub-interval needs, and bounds the loop when it is not smooth.
constexpr int kMaxNewtonSteps = 20;

}  // namespace

double arcLengthBetween(const PositionCurve& curve, double from, double to) {
    double half = (to - from) / 2, mid = (to + from) / 2, sum = 0;
    for (int k = 0; k < 5; ++k) sum += kGaussWeights[k] * length(curve.velocity(mid + half * kGaussNodes[k]));
    return sum * half;
}

ArcLengthTable::ArcLengthTable(const PositionCurve& curve) : curve_(&curve) {
    const auto& keys = curve.times();
    times_.push_back(keys.front());
    lengths_.push_back(0);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        for (int k = 1; k <= kArcLengthSubdivisions; ++k) {
            double t = k == kArcLengthSubdivisions ? keys[i + 1]
                                                   : keys[i] + (keys[i + 1] - keys[i]) * k / kArcLengthSubdivisions;
            lengths_.push_back(lengths_.back() + arcLengthBetween(curve, times_.back(), t));
            times_.push_back(t);
        }
    }
}

double ArcLengthTable::lengthAt(double time) const {
    if (!(time > times_.front())) return 0;
    if (time >= times_.back()) return lengths_.back();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), time) - times_.begin()) - 1;
    return lengths_[i] + arcLengthBetween(*curve_, times_[i], time);
}

double ArcLengthTable::timeAtLength(double s) const {
    if (!(s > 0)) return times_.front();
    if (s >= lengths_.back()) return times_.back();
    std::size_t i = static_cast<std::size_t>(std::upper_bound(lengths_.begin(), lengths_.end(), s) - lengths_.begin()) - 1;
    double lo = times_[i], hi = times_[i + 1];
    // Start from linear interpolation in the table, then Newton on f(t) = s(t) − s, kept
    // inside [lo, hi] (bisection when a step would leave it).
    double span = lengths_[i + 1] - lengths_[i];
    double t = span > 0 ? lo + (hi - lo) * (s - lengths_[i]) / span : lo;
    for (int step = 0; step < kMaxNewtonSteps; ++step) {
        double f = lengths_[i] + arcLengthBetween(*curve_, times_[i], t) - s;
        if (f == 0) return t;
        if (f > 0) hi = t;
        else lo = t;
        double speed = length(curve_->velocity(t));
        double next = speed > 0 ? t - f / speed : (lo + hi) / 2;
        if (!(next >= lo && next <= hi)) next = (lo + hi) / 2;
        if (std::abs(next - t) <= 1e-15 * std::max(1.0, std::abs(t))) return next;
        t = next;
    }
    return t;
}

}  // namespace rasterpipe
