// HeunIntegrator against analytic solutions: exact for a right-hand side linear in t (the
// trapezoid rule integrates it exactly), second order on y' = -y (halving h quarters the error),
// and a non-finite state refused with x unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ode/heun.hpp"

using rotorsim::ode::HeunIntegrator;

TEST(Heun, integrates_a_right_hand_side_linear_in_time_exactly) {
    HeunIntegrator h(1, [](double t, std::span<const double>, std::span<double> d) { d[0] = 3.0 * t + 1.0; }, 0.1);
    std::vector<double> x{2.0};
    h.integrate(0.0, 1.0, x);
    EXPECT_NEAR(x[0], 2.0 + 1.5 + 1.0, 1e-13);  // 2 + 3/2 t^2 + t at t = 1
}

TEST(Heun, is_second_order_on_exponential_decay) {
    auto error = [](double step) {
        HeunIntegrator h(1, [](double, std::span<const double> y, std::span<double> d) { d[0] = -y[0]; }, step);
        std::vector<double> x{1.0};
        h.integrate(0.0, 1.0, x);
        return std::abs(x[0] - std::exp(-1.0));
    };
    const double ratio = error(0.01) / error(0.005);
    EXPECT_NEAR(ratio, 4.0, 0.05);
}

TEST(Heun, refuses_a_non_finite_state_and_leaves_x_unchanged) {
    // A finite but huge rate: the state overflows to infinity in the first step.
    HeunIntegrator h(1, [](double, std::span<const double>, std::span<double> d) { d[0] = 1e308; }, 0.1);
    std::vector<double> x0{1e308};
    std::vector<double> x = x0;
    EXPECT_THROW(h.integrate(0.0, 1.0, x), rotorsim::ode::IntegrationError);
    EXPECT_EQ(x[0], x0[0]);
}
