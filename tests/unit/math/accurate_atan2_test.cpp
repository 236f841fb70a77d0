// accurate_atan2 (the blade-element loop's atan2) against std::atan2 over the full range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "math/accurate_atan2.hpp"

using rotorsim::math::accurate_atan2;
using rotorsim::math::accurate_atan2_regular;

TEST(AccurateAtan2, matches_std_atan2_to_1e_15_rad_in_all_quadrants_and_scales) {
    std::mt19937_64 g(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0), e(-30.0, 30.0);
    double worst = 0.0;
    for (int i = 0; i < 2000000; ++i) {
        const double sy = std::pow(10.0, i % 3 == 0 ? e(g) : 0.1 * e(g));
        const double sx = std::pow(10.0, i % 3 == 0 ? e(g) : 0.1 * e(g));
        const double y = u(g) * sy;
        double x = u(g) * sx;
        if (i % 7 == 0) x = y * (1.0 + 1e-12 * u(g));   // |y| ~ |x| (swap boundary)
        if (i % 11 == 0) x = -y * (1.0 + 1e-3 * u(g));  // near +-3 pi/4
        if (i % 13 == 0) x = y * (0.66 + 1e-9 * u(g));  // the reduction threshold
        const double d = std::fabs(accurate_atan2(y, x) - std::atan2(y, x));
        worst = std::fmax(worst, d);
        ASSERT_LE(d, 1e-15) << "y = " << y << ", x = " << x;
        EXPECT_EQ(accurate_atan2(y, x), accurate_atan2_regular(y, x));
    }
    EXPECT_LE(worst, 1e-15);  // the acceptance bound for use in the rotor was 1e-7 rad
}

TEST(AccurateAtan2, special_values_follow_std_atan2) {
    const double inf = std::numeric_limits<double>::infinity();
    const double vals[] = {0.0, -0.0, 1.0, -1.0, inf, -inf, 3e-310, -3e-310};
    for (double y : vals) {
        for (double x : vals) {
            const double a = accurate_atan2(y, x), b = std::atan2(y, x);
            EXPECT_NEAR(a, b, 1e-15) << "y = " << y << ", x = " << x;
            EXPECT_EQ(std::signbit(a), std::signbit(b)) << "y = " << y << ", x = " << x;
        }
    }
    EXPECT_TRUE(std::isnan(accurate_atan2(std::nan(""), 1.0)));
    EXPECT_TRUE(std::isnan(accurate_atan2(1.0, std::nan(""))));
    EXPECT_EQ(accurate_atan2(0.0, -0.0), std::atan2(0.0, -0.0));  // +pi
    EXPECT_EQ(accurate_atan2(-0.0, -0.0), std::atan2(-0.0, -0.0));  // -pi
}
