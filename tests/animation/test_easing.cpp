// Ease-in/ease-out: end conditions, the speed against finite differences of the distance,
// and hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <rasterpipe/animation/easing.hpp>

using namespace rasterpipe;

TEST(Easing, EndsAtRestAndCoversTheDistance) {
    for (Easing e : {Easing{EaseKind::Sine}, Easing{EaseKind::ConstantAcceleration, 0.2, 0.7},
                     Easing{EaseKind::ConstantAcceleration, 0.5, 0.5}}) {
        EXPECT_DOUBLE_EQ(e.distance(0), 0.0);
        EXPECT_NEAR(e.distance(1), 1.0, 1e-15);
        EXPECT_NEAR(e.speed(0), 0.0, 1e-15);
        EXPECT_NEAR(e.speed(1), 0.0, 1e-15);
        // speed() is the derivative of distance() (central differences, error O(h²)).
        const double h = 1e-6;
        for (double u = 0.01; u < 1; u += 0.0937) {
            double numeric = (e.distance(u + h) - e.distance(u - h)) / (2 * h);
            EXPECT_NEAR(e.speed(u), numeric, 1e-6) << u;
        }
    }
}

TEST(Easing, HandValues) {
    Easing sine{EaseKind::Sine};
    EXPECT_NEAR(sine.distance(0.5), 0.5, 1e-15);
    EXPECT_NEAR(sine.speed(0.5), std::numbers::pi / 2, 1e-15);
    // t1 = 0.2, t2 = 0.7: v0 = 2 / 1.5 = 4/3; at t1 the distance is v0 t1 / 2 = 2/15; the
    // cruise adds v0 · 0.5 = 2/3 by t2: 2/15 + 10/15 = 12/15.
    Easing cruise{EaseKind::ConstantAcceleration, 0.2, 0.7};
    EXPECT_NEAR(cruise.speed(0.5), 4.0 / 3.0, 1e-15);
    EXPECT_NEAR(cruise.distance(0.2), 2.0 / 15.0, 1e-15);
    EXPECT_NEAR(cruise.distance(0.7), 12.0 / 15.0, 1e-15);
    EXPECT_NEAR(Easing{}.distance(0.3), 0.3, 0);
}
