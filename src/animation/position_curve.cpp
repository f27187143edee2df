#include <rasterpipe/animation/position_curve.hpp>

#include <algorithm>
#include <cmath>

namespace rasterpipe {

const char* curveKindName(CurveKind kind) {
    switch (kind) {
        case CurveKind::Linear: return "linear";
        case CurveKind::CatmullRom: return "catmull-rom";
        case CurveKind::Bezier: return "bezier";
    }
    return "?";
}

Vec3d cubicBezier(const Vec3d b[4], double u) {
    // de Casteljau: three rounds of linear interpolation (numerically the most stable form).
    Vec3d p01 = b[0] + (b[1] - b[0]) * u, p12 = b[1] + (b[2] - b[1]) * u, p23 = b[2] + (b[3] - b[2]) * u;
    Vec3d p012 = p01 + (p12 - p01) * u, p123 = p12 + (p23 - p12) * u;
    return p012 + (p123 - p012) * u;
}

Vec3d cubicBezierDerivative(const Vec3d b[4], double u) {
    Vec3d d0 = b[1] - b[0], d1 = b[2] - b[1], d2 = b[3] - b[2];
    Vec3d q01 = d0 + (d1 - d0) * u, q12 = d1 + (d2 - d1) * u;
    return (q01 + (q12 - q01) * u) * 3.0;
}

PositionCurve::PositionCurve(CurveKind kind, std::vector<double> times, std::vector<Vec3d> points)
    : kind_(kind), times_(std::move(times)), points_(std::move(points)) {
    if (times_.empty()) throw std::invalid_argument("a curve needs at least one key");
    for (std::size_t i = 1; i < times_.size(); ++i)
        if (!(times_[i] > times_[i - 1])) throw std::invalid_argument("key times must be strictly increasing");
    const std::size_t expected = kind_ == CurveKind::Bezier ? 3 * (times_.size() - 1) + 1 : times_.size();
    if (points_.size() != expected) {
        throw std::invalid_argument("expected " + std::to_string(expected) + " points for " +
                                    std::to_string(times_.size()) + " key times, got " + std::to_string(points_.size()));
    }
    if (kind_ == CurveKind::CatmullRom && times_.size() > 1) {
        const std::size_t n = times_.size();
        tangents_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
            tangents_[i] = (points_[hi] - points_[lo]) / (times_[hi] - times_[lo]);
        }
    }
}

std::size_t PositionCurve::segmentAt(double time, double& u) const {
    if (times_.size() == 1 || !(time > times_.front())) {
        u = 0;
        return 0;
    }
    if (time >= times_.back()) {
        u = 1;
        return times_.size() - 2;
    }
    std::size_t i = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), time) - times_.begin()) - 1;
    u = (time - times_[i]) / (times_[i + 1] - times_[i]);
    return i;
}

void PositionCurve::controlPoints(std::size_t i, Vec3d b[4]) const {
    const double duration = times_[i + 1] - times_[i];
    switch (kind_) {
        case CurveKind::Linear:
            // A straight segment at constant speed in Bézier form: thirds along the chord.
            b[0] = points_[i];
            b[3] = points_[i + 1];
            b[1] = b[0] + (b[3] - b[0]) / 3.0;
            b[2] = b[0] + (b[3] - b[0]) * (2.0 / 3.0);
            break;
        case CurveKind::CatmullRom:
            // Hermite (p₀, m₀ Δt, p₁, m₁ Δt) is the Bézier p₀, p₀ + m₀Δt/3, p₁ − m₁Δt/3, p₁.
            b[0] = points_[i];
            b[3] = points_[i + 1];
            b[1] = b[0] + tangents_[i] * (duration / 3.0);
            b[2] = b[3] - tangents_[i + 1] * (duration / 3.0);
            break;
        case CurveKind::Bezier:
            for (int k = 0; k < 4; ++k) b[k] = points_[3 * i + static_cast<std::size_t>(k)];
            break;
    }
}

Vec3d PositionCurve::position(double time) const {
    if (times_.size() == 1) return points_.front();
    double u;
    std::size_t i = segmentAt(time, u);
    Vec3d b[4];
    controlPoints(i, b);
    return cubicBezier(b, u);
}

Vec3d PositionCurve::velocity(double time) const {
    if (times_.size() == 1 || time < times_.front() || time > times_.back()) return {0, 0, 0};
    double u;
    std::size_t i = segmentAt(time, u);
    Vec3d b[4];
    controlPoints(i, b);
    return cubicBezierDerivative(b, u) / (times_[i + 1] - times_[i]);
}

}  // namespace rasterpipe
