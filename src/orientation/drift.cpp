// measureDrift (drift.hpp): the notes' three incremental-rotation strategies, run and
// compared with the exact rotation.
#include <rasterpipe/orientation/drift.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <rasterpipe/math/angles.hpp>
#include <rasterpipe/math/mat3.hpp>
#include <rasterpipe/orientation/axis_angle.hpp>
#include <rasterpipe/orientation/orthonormalize.hpp>
#include <rasterpipe/orientation/rotation_matrix.hpp>

namespace rasterpipe {

std::string updateStrategyName(UpdateStrategy strategy) {
    switch (strategy) {
        case UpdateStrategy::TransformData: return "transform data by delta RM";
        case UpdateStrategy::UpdateMatrix: return "update RM by delta RM";
        case UpdateStrategy::UpdateAngle: return "update angle, rebuild RM";
    }
    return "unknown";
}

namespace {

using Exact = long double;

std::array<Vec3<Exact>, 8> cubeCorners() {
    std::array<Vec3<Exact>, 8> corners;
    for (int i = 0; i < 8; ++i) corners[i] = {i & 1 ? 1.0L : -1.0L, i & 2 ? 1.0L : -1.0L, i & 4 ? 1.0L : -1.0L};
    return corners;
}

// The angle as an unevaluated sum high + low (double-word arithmetic): each addition is
// exact to O(ulp²) by Knuth's TwoSum, whatever the magnitudes (Kahan's summation is not
// when the addend, here −2π at a wrap, is larger than the sum).
template <typename T>
void addCompensated(T& high, T& low, T value) {
    T sum = high + value;
    T virtualValue = sum - high;
    T error = (high - (sum - virtualValue)) + (value - virtualValue);  // TwoSum: high + value − sum, exactly
    error += low;
    high = sum + error;                 // FastTwoSum renormalization (|sum| ≥ |error|)
    low = error - (high - sum);
}

// The RM of `angle` about `unitAxis`, by the notes' axis-angle formula.
template <typename T>
Mat3<T> rotationAbout(Vec3<T> unitAxis, T angle) {
    return axisAngleToMatrix(AxisAngle<T>{angle, unitAxis});
}

}  // namespace

template <typename T>
DriftReport measureDrift(const DriftSetup& setup) {
    constexpr T kPi = std::numbers::pi_v<T>;
    const Vec3<T> axis = normalize(Vec3<T>(setup.axis));
    const T delta = static_cast<T>(radians(setup.deltaAngleDegrees));
    const Mat3<T> deltaRotation = rotationAbout(axis, delta);
    const auto corners = cubeCorners();

    std::array<Vec3<T>, 8> points;  // TransformData: the world data, carried along
    for (int i = 0; i < 8; ++i) points[i] = Vec3<T>(corners[i]);
    Mat3<T> frame = Mat3<T>::identity();  // TransformData: the carried unit axes (TUCS)
    Mat3<T> rotation = Mat3<T>::identity();  // UpdateMatrix / UpdateAngle: the RM
    T angle = 0, angleCompensation = 0;      // UpdateAngle
    // 2π as high + low parts: subtracting both keeps the wrap exact to T's rounding.
    const T twoPiHigh = T(2) * kPi;
    const T twoPiLow = static_cast<T>(2.0L * std::numbers::pi_v<Exact> - static_cast<Exact>(twoPiHigh));

    for (int step = 0; step < setup.steps; ++step) {
        switch (setup.strategy) {
            case UpdateStrategy::TransformData:
                for (auto& p : points) p = deltaRotation * p;
                frame = deltaRotation * frame;
                if (setup.orthonormalize) {
                    Mat3<T> repaired = orthonormalizeByCrossProducts(frame);
                    Mat3<T> correction = repaired * frame.inverse();
                    for (auto& p : points) p = correction * p;
                    frame = repaired;
                }
                break;
            case UpdateStrategy::UpdateMatrix:
                rotation = deltaRotation * rotation;
                if (setup.orthonormalize) rotation = orthonormalizeByCrossProducts(rotation);
                break;
            case UpdateStrategy::UpdateAngle:
                if (setup.compensatedAngle) {
                    addCompensated(angle, angleCompensation, delta);
                    if (angle > kPi) {
                        addCompensated(angle, angleCompensation, -twoPiHigh);
                        addCompensated(angle, angleCompensation, -twoPiLow);
                    } else if (angle <= -kPi) {
                        addCompensated(angle, angleCompensation, twoPiHigh);
                        addCompensated(angle, angleCompensation, twoPiLow);
                    }
                } else {
                    angle += delta;
                    if (angle > kPi) angle -= T(2) * kPi;
                    if (angle <= -kPi) angle += T(2) * kPi;
                }
                rotation = rotationAbout(axis, angle);
                if (setup.orthonormalize) rotation = orthonormalizeByCrossProducts(rotation);
                break;
        }
    }

    // The exact rotation by steps · delta (delta and axis as rounded to T), in long double.
    const Vec3<Exact> exactAxis = normalize(Vec3<Exact>(axis));
    const Exact exactAngle = static_cast<Exact>(setup.steps) * static_cast<Exact>(delta);
    const Mat3<Exact> exact = rotationAbout(exactAxis, std::fmod(exactAngle, 2.0L * std::numbers::pi_v<Exact>));

    DriftReport report;
    const Mat3<T>& measured = setup.strategy == UpdateStrategy::TransformData ? frame : rotation;
    report.orthonormalityError = static_cast<double>(orthonormalityError(Mat3<Exact>(measured)));
    for (int i = 0; i < 8; ++i) {
        Vec3<Exact> actual = setup.strategy == UpdateStrategy::TransformData
                                 ? Vec3<Exact>(points[i])
                                 : Vec3<Exact>(rotation * Vec3<T>(corners[i]));
        Vec3<Exact> expected = exact * corners[i];
        report.positionError =
            std::max(report.positionError, static_cast<double>(length(actual - expected) / length(expected)));
    }
    return report;
}

template DriftReport measureDrift<float>(const DriftSetup&);
template DriftReport measureDrift<double>(const DriftSetup&);

}  // namespace rasterpipe
