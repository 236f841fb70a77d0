// flap_sincos (the blades' flap-angle trigonometry, Cephes kernels) against std::sin/std::cos.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "rotor/flap_sincos.hpp"

using rotorsim::rotor::flap_sincos;

TEST(FlapSincos, matches_std_sin_cos_to_2_ulp_of_one_within_pi_over_4) {
    std::mt19937_64 g(2026);
    std::uniform_real_distribution<double> u(-0.25 * std::numbers::pi, 0.25 * std::numbers::pi);
    double worst_s = 0, worst_c = 0;
    for (int i = 0; i < 200000; ++i) {
        double x[4], s[4], c[4];
        for (double& v : x) v = i % 5 == 0 ? 1e-3 * u(g) : u(g);
        flap_sincos(x, 4, s, c);
        for (int k = 0; k < 4; ++k) {
            // Relative to the value for sin (it is ~x near 0), absolute for cos (in [0.7, 1]).
            worst_s = std::fmax(worst_s, std::fabs(s[k] - std::sin(x[k])) / std::fmax(std::fabs(std::sin(x[k])), 1e-300));
            worst_c = std::fmax(worst_c, std::fabs(c[k] - std::cos(x[k])));
        }
    }
    std::printf("worst relative sin error %.3g, absolute cos error %.3g\n", worst_s, worst_c);
    EXPECT_LE(worst_s, 4.5e-16);  // Cephes quotes 2.2e-16 peak relative; 2 ulp with the reference's own
    EXPECT_LE(worst_c, 2.3e-16);  // rounding
}

TEST(FlapSincos, falls_back_to_std_beyond_pi_over_4_and_for_special_values) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
    const double x[] = {0.0, -0.0, 0.8, -2.0, 100.0, inf, nan, 0.3};
    double s[8], c[8];
    flap_sincos(x, 8, s, c);
    for (int k = 2; k < 6; ++k) {
        if (std::isfinite(x[k])) {
            EXPECT_EQ(s[k], std::sin(x[k])) << x[k];
            EXPECT_EQ(c[k], std::cos(x[k])) << x[k];
        } else {
            EXPECT_TRUE(std::isnan(s[k]) && std::isnan(c[k]));
        }
    }
    EXPECT_TRUE(std::isnan(s[6]) && std::isnan(c[6]));
    EXPECT_EQ(s[0], 0.0);
    EXPECT_EQ(c[0], 1.0);
    EXPECT_TRUE(std::signbit(s[1]));  // sin(-0) = -0
    EXPECT_NEAR(s[7], std::sin(0.3), 1e-16);  // the small angles of a mixed call keep the kernel
}
