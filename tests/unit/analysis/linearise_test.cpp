// Linearisation of nonlinear systems with known Jacobians, through the generic function form and
// through a model::Model with named inputs; quasi-static elimination.
#include <cmath>

#include <gtest/gtest.h>

#include "analysis/linearise.hpp"
#include "analysis/modes.hpp"

using namespace rotorsim::analysis;

namespace {

// x1' = x1 x2 + sin(u1) + x3^2;  x2' = x1^2 - cos(x2) + u1 x1 + 0.5 u2;  x3' = -4 x3 + x1 + u2^3
void f_nl(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& d) {
    d.resize(3);
    d << x(0) * x(1) + std::sin(u(0)) + x(2) * x(2), x(0) * x(0) - std::cos(x(1)) + u(0) * x(0) + 0.5 * u(1),
        -4.0 * x(2) + x(0) + u(1) * u(1) * u(1);
}

Eigen::MatrixXd exact_a(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    Eigen::MatrixXd a(3, 3);
    a << x(1), x(0), 2 * x(2), 2 * x(0) + u(0), std::sin(x(1)), 0, 1, 0, -4;
    return a;
}
Eigen::MatrixXd exact_b(const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    Eigen::MatrixXd b(3, 2);
    b << std::cos(u(0)), 0, x(0), 0.5, 0, 3 * u(1) * u(1);
    return b;
}

class ToyModel : public rotorsim::model::Model {
public:
    double u1 = 0.2, u2 = -0.7;
    void initialize(double) override {}
    std::size_t state_size() const override { return 3; }
    void derivatives(double, std::span<const double> x, std::span<double> xdot) const override {
        Eigen::VectorXd xv(3), d;
        xv << x[0], x[1], x[2];
        f_nl(xv, Eigen::Vector2d(u1, u2), d);
        for (int i = 0; i < 3; ++i) xdot[static_cast<std::size_t>(i)] = d(i);
    }
    void update_outputs(double, std::span<const double>) override {}
};

}  // namespace

TEST(Linearise, central_differences_reproduce_the_analytic_jacobians) {
    const Eigen::Vector3d x0(0.7, -0.4, 0.3);
    const Eigen::Vector2d u0(0.2, -0.7);
    const std::vector<Perturbation> sx(3, Perturbation{1e-4, false}), su(2, Perturbation{1e-4, false});
    const auto lin = linearise(f_nl, x0, u0, sx, su);
    EXPECT_LT((lin.A - exact_a(x0, u0)).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((lin.B - exact_b(x0, u0)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Linearise, one_sided_differences_are_first_order_and_take_the_requested_side) {
    const Eigen::Vector3d x0(0.7, -0.4, 0.3);
    const Eigen::Vector2d u0(0.2, -0.7);
    std::vector<Perturbation> sx(3, Perturbation{1e-4, false}), su(2, Perturbation{1e-4, false});
    sx[2] = Perturbation{1e-3, true};   // forward: d(x3^2)/dx3 = 2 x3 + h exactly
    su[1] = Perturbation{-1e-3, true};  // backward: d(u2^3)/du2 = 3u2^2 - 3 u2 h + h^2
    const auto lin = linearise(f_nl, x0, u0, sx, su);
    EXPECT_NEAR(lin.A(0, 2), 2 * 0.3 + 1e-3, 1e-10);
    const double h = -1e-3;
    EXPECT_NEAR(lin.B(2, 1), 3 * 0.49 + 3 * -0.7 * h + h * h, 1e-10);
}

TEST(Linearise, model_inputs_are_perturbed_through_their_members_and_restored) {
    ToyModel m;
    const Eigen::Vector3d x0(0.7, -0.4, 0.3);
    std::vector<ModelInput> inputs{
        {"u1", [](rotorsim::model::Model& mm) -> double& { return static_cast<ToyModel&>(mm).u1; }, {1e-4, false}},
        {"u2", [](rotorsim::model::Model& mm) -> double& { return static_cast<ToyModel&>(mm).u2; }, {1e-4, false}}};
    const auto lin = linearise_model(m, 0.0, x0, inputs, std::vector<Perturbation>(3, {1e-4, false}), {"a", "b", "c"});
    EXPECT_LT((lin.A - exact_a(x0, Eigen::Vector2d(0.2, -0.7))).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((lin.B - exact_b(x0, Eigen::Vector2d(0.2, -0.7))).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_EQ(m.u1, 0.2);
    EXPECT_EQ(m.u2, -0.7);
    EXPECT_EQ(lin.input_names[1], "u2");
    EXPECT_EQ(lin.state_names[2], "c");
}

TEST(Linearise, quasi_static_elimination_keeps_the_steady_state_gain_and_the_slow_pole) {
    // Slow x1' = -0.1 x1 + x2 + u;  fast x2' = -50 (x2 - 0.2 x1) + 3 u.
    LinearModel full;
    full.A.resize(2, 2);
    full.A << -0.1, 1.0, 10.0, -50.0;
    full.B.resize(2, 1);
    full.B << 1.0, 3.0;
    full.state_names = {"slow", "fast"};
    const auto red = eliminate_quasi_static(full, {1});
    ASSERT_EQ(red.A.rows(), 1);
    EXPECT_NEAR(red.A(0, 0), -0.1 - 1.0 / -50.0 * 10.0, 1e-14);  // A11 - A12 A22^-1 A21 = 0.1
    EXPECT_NEAR(red.B(0, 0), 1.0 - 1.0 / -50.0 * 3.0, 1e-14);
    EXPECT_EQ(red.state_names[0], "slow");
    // Steady-state gain -A^-1 B of x1 identical for both models.
    const Eigen::VectorXd g_full = -full.A.fullPivLu().solve(full.B);
    EXPECT_NEAR(-red.B(0, 0) / red.A(0, 0), g_full(0), 1e-12);
    // Slow eigenvalue of the full model close to the reduced one (singular perturbation).
    const auto ev = eigenvalues(full.A);
    EXPECT_NEAR(ev(1).real(), red.A(0, 0), 0.01);
    LinearModel singular = full;
    singular.A(1, 1) = 0.0;
    EXPECT_THROW(eliminate_quasi_static(singular, {1}), std::runtime_error);
}
