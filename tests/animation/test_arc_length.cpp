// Arc length: against closed forms, and motion reparameterized by arc length at constant
// speed within 1 % (the requirement; measured, it is far tighter).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/animation/arc_length.hpp>

using namespace rasterpipe;

TEST(ArcLength, StraightLineAndQuarterCircle) {
    PositionCurve line(CurveKind::Linear, {0, 1, 3}, {{0, 0, 0}, {3, 4, 0}, {3, 4, 12}});
    ArcLengthTable lineTable(line);
    EXPECT_NEAR(lineTable.totalLength(), 17.0, 1e-12);
    EXPECT_NEAR(lineTable.lengthAt(0.5), 2.5, 1e-12);
    EXPECT_NEAR(lineTable.timeAtLength(11.0), 2.0, 1e-12);

    // A cubic Bézier approximating a quarter of the unit circle (k = 4(√2 − 1)/3): its
    // length is π/2 to within the approximation's radial error (< 2.8e-4 relative).
    const double k = 4 * (std::sqrt(2.0) - 1) / 3;
    PositionCurve arc(CurveKind::Bezier, {0, 1}, {{1, 0, 0}, {1, k, 0}, {k, 1, 0}, {0, 1, 0}});
    EXPECT_NEAR(ArcLengthTable(arc).totalLength(), std::numbers::pi / 2, std::numbers::pi / 2 * 2.8e-4);
}

TEST(ArcLength, ReparameterizedSpeedIsConstantWithinOnePercent) {
    // A Catmull-Rom path with very uneven key spacing: its own speed varies by a factor of
    // many; moving by equal arc-length steps it must not.
    PositionCurve curve(CurveKind::CatmullRom, {0, 0.2, 2, 2.5, 6},
                        {{0, 0, 0}, {4, 1, 0}, {5, 5, 1}, {0, 6, 2}, {-3, 0, 0}});
    ArcLengthTable table(curve);
    const double total = table.totalLength();
    const int steps = 400;
    double slowest = 1e300, fastest = 0, rawSlowest = 1e300, rawFastest = 0;
    for (int i = 0; i < steps; ++i) {
        double s0 = total * i / steps, s1 = total * (i + 1) / steps;
        // The chord between consecutive samples, per unit of arc length asked for.
        double chord = length(curve.position(table.timeAtLength(s1)) - curve.position(table.timeAtLength(s0)));
        double speed = chord / (total / steps);
        slowest = std::min(slowest, speed);
        fastest = std::max(fastest, speed);
        double t0 = 6.0 * i / steps, t1 = 6.0 * (i + 1) / steps;
        double raw = length(curve.position(t1) - curve.position(t0)) / (t1 - t0);
        rawSlowest = std::min(rawSlowest, raw);
        rawFastest = std::max(rawFastest, raw);
    }
    // A chord is shorter than its arc by O(step² κ²): bounded well below 1 % here.
    EXPECT_GT(slowest, 0.99);
    EXPECT_LT(fastest, 1.0 + 1e-9);
    EXPECT_GT(rawFastest / rawSlowest, 3.0);  // the uneven timing the table corrects
    // timeAtLength inverts lengthAt.
    for (double s : {0.1, 3.0, total / 2, total - 0.01}) EXPECT_NEAR(table.lengthAt(table.timeAtLength(s)), s, 1e-9 * total);
}
