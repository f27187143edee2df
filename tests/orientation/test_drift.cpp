// The notes' accumulated round-off experiment: incremental updates without
// orthonormalization lose orthonormality in proportion to the number of steps; with
// orthonormalization, or when the angle is updated and the RM rebuilt, they do not.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include <rasterpipe/orientation/drift.hpp>

using namespace rasterpipe;

namespace {

constexpr int kSteps = 10000;
constexpr int kFewSteps = 100;

DriftReport run(bool isFloat, UpdateStrategy strategy, bool orthonormalize, int steps, bool compensated = true) {
    DriftSetup setup;
    setup.strategy = strategy;
    setup.orthonormalize = orthonormalize;
    setup.steps = steps;
    setup.compensatedAngle = compensated;
    DriftReport report = isFloat ? measureDrift<float>(setup) : measureDrift<double>(setup);
    std::printf("%-6s %-28s %-18s %6d steps: orthonormality %.3g, position %.3g\n", isFloat ? "float" : "double",
                updateStrategyName(strategy).c_str(), orthonormalize ? "orthonormalized" : "plain", steps,
                report.orthonormalityError, report.positionError);
    return report;
}

class Drift : public ::testing::TestWithParam<bool> {
protected:
    bool isFloat() const { return GetParam(); }
    // Unit roundoff × 2 (machine epsilon) of the precision under test.
    double epsilon() const {
        return isFloat() ? std::numeric_limits<float>::epsilon() : std::numeric_limits<double>::epsilon();
    }
};

}  // namespace

TEST_P(Drift, IncrementalUpdatesWithoutOrthonormalizationDrift) {
    for (UpdateStrategy strategy : {UpdateStrategy::TransformData, UpdateStrategy::UpdateMatrix}) {
        DriftReport few = run(isFloat(), strategy, false, kFewSteps);
        DriftReport many = run(isFloat(), strategy, false, kSteps);
        // Grows with the number of steps (100× the steps: at least 10× the error) …
        EXPECT_GT(many.orthonormalityError, 10 * few.orthonormalityError);
        // … to far beyond rounding: over a thousand epsilons after 10⁴ steps.
        EXPECT_GT(many.orthonormalityError, 1000 * epsilon());
        EXPECT_GT(many.positionError, 100 * epsilon());
    }
}

TEST_P(Drift, OrthonormalizedAndRebuiltMatricesDoNotDrift) {
    // Bounded by a few roundings, whatever the number of steps: one orthonormalization or one
    // rebuild leaves at most a few ulps (4 ε).
    for (int steps : {kFewSteps, kSteps}) {
        for (UpdateStrategy strategy : {UpdateStrategy::TransformData, UpdateStrategy::UpdateMatrix}) {
            EXPECT_LT(run(isFloat(), strategy, true, steps).orthonormalityError, 4 * epsilon());
        }
        for (bool orthonormalize : {false, true}) {
            DriftReport rebuilt = run(isFloat(), UpdateStrategy::UpdateAngle, orthonormalize, steps);
            EXPECT_LT(rebuilt.orthonormalityError, 4 * epsilon());
            // The rebuilt RM's position error is bounded too (the angle is carried exactly).
            EXPECT_LT(rebuilt.positionError, 4 * epsilon());
        }
    }
}

TEST_P(Drift, OrthonormalizationRepairsShapeNotPhase) {
    // Orthonormalized incremental updates still accumulate the angle error of the rounded
    // delta RM: the position error grows with the steps although orthonormality does not.
    for (UpdateStrategy strategy : {UpdateStrategy::TransformData, UpdateStrategy::UpdateMatrix}) {
        DriftReport few = run(isFloat(), strategy, true, kFewSteps);
        DriftReport many = run(isFloat(), strategy, true, kSteps);
        EXPECT_GT(many.positionError, 10 * few.positionError);
        EXPECT_GT(many.positionError, 100 * epsilon());
    }
    // And a plain `angle += delta` drifts in phase too, where the compensated angle does not.
    DriftReport naive = run(isFloat(), UpdateStrategy::UpdateAngle, false, kSteps, false);
    EXPECT_GT(naive.positionError, 100 * epsilon());
}

INSTANTIATE_TEST_SUITE_P(FloatAndDouble, Drift, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Float" : "Double"; });

TEST(DriftLong, HundredThousandStepsDouble) {
    // The notes' point at 10⁵ steps: plain incremental update 10⁴× rounding, the others at it.
    DriftReport plain = run(false, UpdateStrategy::UpdateMatrix, false, 100000);
    DriftReport repaired = run(false, UpdateStrategy::UpdateMatrix, true, 100000);
    DriftReport rebuilt = run(false, UpdateStrategy::UpdateAngle, false, 100000);
    EXPECT_GT(plain.orthonormalityError, 1e4 * std::numeric_limits<double>::epsilon());
    EXPECT_LT(repaired.orthonormalityError, 4 * std::numeric_limits<double>::epsilon());
    EXPECT_LT(rebuilt.orthonormalityError, 4 * std::numeric_limits<double>::epsilon());
    EXPECT_LT(rebuilt.positionError, 4 * std::numeric_limits<double>::epsilon());
}
