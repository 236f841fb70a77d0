// Generic damped Newton solver: known roots, step limits, scaling, and honest failure reports.
#include <cmath>

#include <gtest/gtest.h>

#include "analysis/newton.hpp"

using namespace rotorsim::analysis;

TEST(Newton, finds_the_intersection_of_a_circle_and_a_line) {
    // x^2 + y^2 = 4, x = y  ->  (sqrt 2, sqrt 2)
    auto f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r.resize(2);
        r << x(0) * x(0) + x(1) * x(1) - 4.0, x(0) - x(1);
    };
    NewtonOptions o;
    o.tolerance = 1e-13;
    const auto res = solve_newton(f, Eigen::Vector2d(1.0, 0.5), o);
    ASSERT_TRUE(res.converged) << res.message;
    EXPECT_NEAR(res.x(0), std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(res.x(1), std::sqrt(2.0), 1e-12);
    EXPECT_LE(res.iterations, 8);
    EXPECT_LE(res.weighted_max, 1e-13);
    EXPECT_EQ(res.history.size(), static_cast<std::size_t>(res.iterations) + 1);
}

TEST(Newton, scaled_unknowns_and_weighted_residuals_reach_the_root_of_a_badly_scaled_system) {
    // Unknowns of 1e-3 and 1e3, residuals of 1e4 and 1e-2: root (2e-3, 3e3).
    auto f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r.resize(2);
        r << 1e7 * (x(0) - 2e-3) + 1e-3 * (x(1) - 3e3), 1e-5 * (x(1) - 3e3) * (1.0 + (x(1) - 3e3) / 1e4);
    };
    NewtonOptions o;
    o.unknown_scale = Eigen::Vector2d(1e-3, 1e3);
    o.residual_scale = Eigen::Vector2d(1e4, 1e-2);
    o.tolerance = 1e-12;
    const auto res = solve_newton(f, Eigen::Vector2d(1e-3, 2.5e3), o);
    ASSERT_TRUE(res.converged) << res.message;
    EXPECT_NEAR(res.x(0), 2e-3, 1e-14);
    EXPECT_NEAR(res.x(1), 3e3, 1e-8);
    EXPECT_LT(res.jacobian_condition, 10.0);  // scaling makes the system well conditioned
}

TEST(Newton, step_limit_and_line_search_tame_arctan) {
    // Plain Newton on atan(x) diverges from |x0| > 1.39; the damped variant converges to 0.
    auto f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r.resize(1);
        r(0) = std::atan(x(0));
    };
    NewtonOptions o;
    o.tolerance = 1e-14;
    const auto res = solve_newton(f, Eigen::VectorXd::Constant(1, 3.0), o);
    ASSERT_TRUE(res.converged) << res.message;
    EXPECT_NEAR(res.x(0), 0.0, 1e-14);

    NewtonOptions limited = o;
    limited.max_step = Eigen::VectorXd::Constant(1, 0.1);
    const auto res2 = solve_newton(f, Eigen::VectorXd::Constant(1, 3.0), limited);
    ASSERT_TRUE(res2.converged) << res2.message;
    EXPECT_GE(res2.iterations, 30);  // 3.0 / 0.1 steps at least, minus none: the limit binds
}

TEST(Newton, reports_failure_with_the_worst_residual_by_name) {
    // y has a root, x^2 + 1 has none: the solver must say so and name "no_root".
    auto f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r.resize(2);
        r << x(0) * x(0) + 1.0, x(1) - 1.0;
    };
    NewtonOptions o;
    o.residual_names = {"no_root", "easy"};
    o.unknown_names = {"x", "y"};
    const auto res = solve_newton(f, Eigen::Vector2d(0.5, 0.0), o);
    EXPECT_FALSE(res.converged);
    EXPECT_EQ(res.worst_residual, 0);
    EXPECT_NE(res.message.find("no_root"), std::string::npos) << res.message;
    EXPECT_GE(res.residual(0), 1.0);
}

TEST(Newton, reports_a_singular_jacobian) {
    auto f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r.resize(2);
        r << x(0) + x(1) - 1.0, 2.0 * (x(0) + x(1)) - 3.0;  // inconsistent, rank 1
    };
    const auto res = solve_newton(f, Eigen::Vector2d(0.0, 0.0), NewtonOptions{});
    EXPECT_FALSE(res.converged);
    EXPECT_NE(res.message.find("singular"), std::string::npos) << res.message;
}

TEST(Newton, numerical_jacobian_matches_the_analytic_one) {
    auto f = [](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r.resize(2);
        r << std::sin(x(0)) * x(1), std::exp(x(0)) + x(1) * x(1) * x(1);
    };
    const Eigen::Vector2d x(0.3, -1.2);
    Eigen::VectorXd f0;
    f(x, f0);
    Eigen::Matrix2d exact;
    exact << std::cos(0.3) * -1.2, std::sin(0.3), std::exp(0.3), 3.0 * 1.44;
    const auto central = numerical_jacobian(f, x, Eigen::Vector2d(1e-5, 1e-5), true, f0);
    const auto forward = numerical_jacobian(f, x, Eigen::Vector2d(1e-7, 1e-7), false, f0);
    EXPECT_LT((central - exact).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((forward - exact).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_GT((forward - exact).cwiseAbs().maxCoeff(), 1e-10);  // first-order error is visible
}
