// Eigen-analysis: eigenvalues of a known system to 1e-10, pole parameters, mode names, and
// Padfield-normalised derivatives of a rigid body with known aerodynamics.
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "analysis/modes.hpp"
#include "analysis/padfield_derivatives.hpp"

using namespace rotorsim::analysis;
using cd = std::complex<double>;

TEST(Modes, eigenvalues_of_a_similarity_transformed_block_system_are_reproduced_to_1e_10) {
    // Known spectrum: -0.5 +- 2i, 0.3 +- 0.4i, -3, 0.1, -1e-3; hidden by a dense, well-conditioned T.
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(7, 7);
    d.block<2, 2>(0, 0) << -0.5, 2.0, -2.0, -0.5;
    d.block<2, 2>(2, 2) << 0.3, 0.4, -0.4, 0.3;
    d(4, 4) = -3.0;
    d(5, 5) = 0.1;
    d(6, 6) = -1e-3;
    Eigen::MatrixXd t(7, 7);
    for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 7; ++j) t(i, j) = (i == j ? 2.0 : 0.0) + 0.3 * std::sin(1.0 + i * 7 + j * 3);
    const Eigen::MatrixXd a = t * d * t.inverse();
    const Eigen::VectorXcd ev = eigenvalues(a);
    const cd expected[7] = {{-3, 0}, {-0.5, -2}, {-0.5, 2}, {-1e-3, 0}, {0.1, 0}, {0.3, -0.4}, {0.3, 0.4}};
    for (int i = 0; i < 7; ++i) EXPECT_LT(std::abs(ev(i) - expected[i]), 1e-10) << i << " " << ev(i);

    const auto modes = modal_analysis(a);
    ASSERT_EQ(modes.size(), 5u);  // pairs once
    EXPECT_LT(std::abs(modes.front().eigenvalue - cd(0.3, 0.4)), 1e-10);  // most unstable first
    EXPECT_NEAR(modes.front().time_to_double, std::log(2.0) / 0.3, 1e-9);
    EXPECT_NEAR(modes.front().damping_ratio, -0.6, 1e-10);
    EXPECT_NEAR(modes.front().period, 2 * M_PI / 0.4, 1e-8);
    const Mode& pair = modes[3];
    EXPECT_LT(std::abs(pair.eigenvalue - cd(-0.5, 2.0)), 1e-10);
    EXPECT_NEAR(pair.natural_frequency, std::sqrt(4.25), 1e-10);
    EXPECT_NEAR(pair.damping_ratio, 0.5 / std::sqrt(4.25), 1e-10);
    EXPECT_NEAR(pair.time_to_half, std::log(2.0) / 0.5, 1e-9);
    EXPECT_TRUE(std::isinf(pair.time_to_double));
    const Mode& real = modes[4];
    EXPECT_NEAR(real.eigenvalue.real(), -3.0, 1e-10);
    EXPECT_FALSE(real.oscillatory);
    EXPECT_NEAR(real.time_constant, 1.0 / 3.0, 1e-10);
    // Eigenvector: A v = l v.
    Eigen::VectorXcd res = a.cast<cd>() * pair.eigenvector - pair.eigenvalue * pair.eigenvector;
    EXPECT_LT(res.norm(), 1e-10);
}

TEST(Modes, modes_of_a_decoupled_padfield_system_get_their_names) {
    // States u w q theta v p phi r psi, each mode built into its own states:
    //   phugoid in (u, theta): 0.05 +- 0.4i;  short period in (w, q): -1 +- 2i;
    //   Dutch roll in (v, r): -0.3 +- 1.5i; roll subsidence p: -3; spiral phi: -0.05; psi' = r.
    const std::vector<std::string> names{"u", "w", "q", "theta", "v", "p", "phi", "r", "psi"};
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(9, 9);
    auto pair = [&](int i, int j, double re, double im, double scale) {
        a(i, i) = re; a(j, j) = re; a(i, j) = im * scale; a(j, i) = -im / scale;
    };
    pair(0, 3, 0.05, 0.4, 10.0);  // u in m/s, theta in rad
    pair(1, 2, -1.0, 2.0, 10.0);  // w in m/s, q in rad/s
    pair(4, 7, -0.3, 1.5, 10.0);  // v, r
    a(5, 5) = -3.0;
    a(6, 5) = 1.0;                // phi' = p - 0.05 phi
    a(6, 6) = -0.05;
    a(8, 7) = 1.0;                // psi' = r
    const auto modes = modal_analysis(a, names);
    auto find = [&](const std::string& n) -> const Mode* {
        for (const auto& m : modes) if (m.name == n) return &m;
        return nullptr;
    };
    for (const char* n : {"phugoid", "short period", "Dutch roll", "roll subsidence", "spiral", "heading"})
        ASSERT_NE(find(n), nullptr) << n;
    EXPECT_LT(std::abs(find("phugoid")->eigenvalue - cd(0.05, 0.4)), 1e-12);
    EXPECT_LT(std::abs(find("short period")->eigenvalue - cd(-1.0, 2.0)), 1e-12);
    EXPECT_LT(std::abs(find("Dutch roll")->eigenvalue - cd(-0.3, 1.5)), 1e-12);
    EXPECT_NEAR(find("roll subsidence")->eigenvalue.real(), -3.0, 1e-12);
    EXPECT_NEAR(find("spiral")->eigenvalue.real(), -0.05, 1e-12);
    EXPECT_NEAR(find("phugoid")->longitudinal_share, 1.0, 1e-12);
    EXPECT_NEAR(find("Dutch roll")->longitudinal_share, 0.0, 1e-12);
}

TEST(Modes, heave_and_pitch_subsidences_are_told_apart) {
    const std::vector<std::string> names{"u", "w", "q", "theta", "v", "p", "phi", "r"};
    Eigen::MatrixXd a = Eigen::MatrixXd::Identity(8, 8) * -0.7;
    a(1, 1) = -0.3;  // w alone: heave subsidence
    a(2, 2) = -2.0;  // q alone: pitch subsidence
    a(3, 2) = 1.0;
    a(3, 3) = -1e-2;
    const auto modes = modal_analysis(a, names);
    int heave = 0, pitch = 0;
    for (const auto& m : modes) {
        if (m.name == "heave subsidence") { ++heave; EXPECT_NEAR(m.eigenvalue.real(), -0.3, 1e-12); }
        if (m.name == "pitch subsidence") ++pitch;
    }
    EXPECT_EQ(heave, 1);
    EXPECT_GE(pitch, 1);
}

TEST(PadfieldDerivatives, removing_kinematics_gravity_and_gyroscopics_leaves_the_aerodynamics) {
    // Rigid body in Padfield's 8 states with known aerodynamic derivatives F/m = D x, I^-1 M = E x,
    // linearised analytically at a trim with u = 40, w = 2, v = 1 and a small turn rate.
    RigidBodyTrimState t{40.0, 1.0, 2.0, -0.002, 0.01, 0.1, 5000.0, 20000.0, 18000.0, 2000.0};
    const std::vector<std::string> names{"u", "w", "q", "theta", "v", "p", "phi", "r"};
    // Aerodynamic part (u v w p q r order) and the full A from the nonlinear equations.
    Eigen::Matrix<double, 6, 6> aero;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) aero(i, j) = 0.01 * (i + 1) - 0.02 * j + (i == j ? -0.5 : 0.0);
    Eigen::Matrix3d inertia;
    inertia << t.ixx, 0, -t.ixz, 0, t.iyy, 0, -t.ixz, 0, t.izz;
    const double th = 0.05, ph = 0.1, g = 9.80665;
    auto f = [&](const Eigen::Matrix<double, 8, 1>& x8) {
        // x8 in Padfield order: u w q theta v p phi r
        const Eigen::Matrix<double, 6, 1> s = (Eigen::Matrix<double, 6, 1>() << x8(0), x8(4), x8(1), x8(5), x8(2), x8(7)).finished();
        const Eigen::Matrix<double, 6, 1> s0 = (Eigen::Matrix<double, 6, 1>() << t.u, t.v, t.w, t.p, t.q, t.r).finished();
        const Eigen::Matrix<double, 6, 1> aer = aero * (s - s0);
        const Eigen::Vector3d om(s(3), s(4), s(5)), vel(s(0), s(1), s(2));
        const Eigen::Vector3d grav(-g * std::sin(x8(3)), g * std::cos(x8(3)) * std::sin(x8(6)),
                                   g * std::cos(x8(3)) * std::cos(x8(6)));
        const Eigen::Vector3d acc = aer.head<3>() + grav - om.cross(vel);
        const Eigen::Vector3d ang = aer.tail<3>() - inertia.inverse() * om.cross(inertia * om);
        Eigen::Matrix<double, 8, 1> d;
        d << acc(0), acc(2), ang(1), 0, acc(1), ang(0), 0, ang(2);
        return d;
    };
    Eigen::Matrix<double, 8, 1> x0;
    x0 << t.u, t.w, t.q, th, t.v, t.p, ph, t.r;
    LinearModel lin;
    lin.A.resize(8, 8);
    for (int j = 0; j < 8; ++j) {
        Eigen::Matrix<double, 8, 1> xp = x0, xm = x0;
        xp(j) += 1e-5;
        xm(j) -= 1e-5;
        lin.A.col(j) = (f(xp) - f(xm)) / 2e-5;
    }
    lin.B = Eigen::MatrixXd::Ones(8, 1);
    lin.state_names = names;
    lin.input_names = {"theta0"};
    const auto d = padfield_derivatives(lin, t);
    const int body_of_padfield[6] = {0, 2, 4, 1, 3, 5};
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            EXPECT_NEAR(d.stability(i, j), aero(body_of_padfield[i], body_of_padfield[j]), 1e-8) << i << "," << j;
    EXPECT_NEAR(d("X_u"), aero(0, 0), 1e-8);
    EXPECT_NEAR(d("N_p"), aero(5, 3), 1e-8);
    EXPECT_NEAR(d("Z_q"), aero(2, 4), 1e-8);
    EXPECT_EQ(d("M_theta0"), 1.0);
    EXPECT_THROW(d("Q_u"), std::out_of_range);
}
