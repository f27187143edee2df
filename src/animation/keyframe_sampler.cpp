#include <rasterpipe/animation/keyframe_sampler.hpp>

#include <algorithm>
#include <cmath>

#include <rasterpipe/orientation/interpolation.hpp>

namespace rasterpipe {

namespace {

// The value of key k (the middle element of a CUBICSPLINE triple).
const double* keyValue(const KeyframeSampler& s, std::size_t k) {
    if (s.interpolation == KeyframeInterpolation::CubicSpline) return s.values.data() + (3 * k + 1) * s.width;
    return s.values.data() + k * s.width;
}

void normalizeQuaternion(double* q) {
    double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (len > 0)
        for (int i = 0; i < 4; ++i) q[i] /= len;
}

}  // namespace

void sampleKeyframes(const KeyframeSampler& s, double time, double* out) {
    const std::size_t n = s.times.size(), w = s.width;
    // Clamping (§3.11) — and NaN times take the first key.
    if (n == 1 || !(time > s.times.front())) {
        std::copy_n(keyValue(s, 0), w, out);
        return;
    }
    if (time >= s.times.back()) {
        std::copy_n(keyValue(s, n - 1), w, out);
        return;
    }
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin()) - 1;
    const double duration = s.times[k + 1] - s.times[k];
    const double u = (time - s.times[k]) / duration;
    switch (s.interpolation) {
        case KeyframeInterpolation::Step:
            std::copy_n(keyValue(s, k), w, out);
            return;
        case KeyframeInterpolation::Linear: {
            const double* a = keyValue(s, k);
            const double* b = keyValue(s, k + 1);
            if (s.isRotation) {
                // glTF (x, y, z, w) → rasterpipe [s, v] and back.
                Quaterniond qa{a[3], a[0], a[1], a[2]}, qb{b[3], b[0], b[1], b[2]};
                Quaterniond q = slerp(qa, qb, u);
                out[0] = q.v.x, out[1] = q.v.y, out[2] = q.v.z, out[3] = q.s;
                return;
            }
            for (std::size_t c = 0; c < w; ++c) out[c] = a[c] * (1 - u) + b[c] * u;
            return;
        }
        case KeyframeInterpolation::CubicSpline: {
            const double* v0 = s.values.data() + (3 * k + 1) * w;
            const double* b0 = s.values.data() + (3 * k + 2) * w;       // out-tangent of key k
            const double* v1 = s.values.data() + (3 * (k + 1) + 1) * w;
            const double* a1 = s.values.data() + (3 * (k + 1)) * w;     // in-tangent of key k+1
            const double u2 = u * u, u3 = u2 * u;
            const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
            for (std::size_t c = 0; c < w; ++c)
                out[c] = h00 * v0[c] + h10 * duration * b0[c] + h01 * v1[c] + h11 * duration * a1[c];
            if (s.isRotation) normalizeQuaternion(out);
            return;
        }
    }
}

}  // namespace rasterpipe
