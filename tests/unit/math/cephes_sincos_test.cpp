// The Cephes sin/cos kernels and the reduced form (math/cephes_sincos.hpp) against std::sin/cos.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "math/cephes_sincos.hpp"

using rotorsim::math::sincos_reduced;

TEST(CephesSincos, reduced_form_matches_std_to_about_one_ulp_up_to_1e6_rad) {
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst = 0;
    for (int i = 0; i < 400000; ++i) {
        // Small angles, a few turns, and a rotor azimuth after hours of flight.
        const double x = u(g) * (i % 3 == 0 ? 1.0 : i % 3 == 1 ? 30.0 : 1e6);
        double s, c;
        sincos_reduced(x, s, c);
        worst = std::fmax(worst, std::fmax(std::fabs(s - std::sin(x)), std::fabs(c - std::cos(x))));
    }
    std::printf("worst absolute difference from std::sin/cos: %.3g\n", worst);
    EXPECT_LE(worst, 3.4e-16);  // 1.5 ulp of values near 1
}

TEST(CephesSincos, quadrant_points_signed_zero_and_special_values) {
    const double pi = 3.14159265358979323846;
    double s, c;
    for (int k = -8; k <= 8; ++k) {
        sincos_reduced(k * 0.5 * pi, s, c);
        EXPECT_NEAR(s, std::sin(k * 0.5 * pi), 3e-16) << k;
        EXPECT_NEAR(c, std::cos(k * 0.5 * pi), 3e-16) << k;
    }
    sincos_reduced(-0.0, s, c);
    EXPECT_TRUE(s == 0.0 && std::signbit(s));
    EXPECT_EQ(c, 1.0);
    sincos_reduced(2e6, s, c);  // beyond the reduction's range: std itself
    EXPECT_EQ(s, std::sin(2e6));
    EXPECT_EQ(c, std::cos(2e6));
    sincos_reduced(std::numeric_limits<double>::infinity(), s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
    sincos_reduced(std::nan(""), s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}
