// Tests of the E -> B attitude quaternion (src/math/quaternion.hpp), helicopter-model-spec.md §9.2
// and the §9.4 oracles.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "math/quaternion.hpp"
#include "math/rotation.hpp"

using namespace rotorsim::math;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = std::numbers::pi;

Matrix3d r1(double a) { Matrix3d m; m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a); return m; }
Matrix3d r2(double a) { Matrix3d m; m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a); return m; }
Matrix3d r3(double a) { Matrix3d m; m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1; return m; }

// One RK4 step of the quaternion kinematics with a time-dependent body rate.
template <class Rates>
Quaternion rk4_quaternion(const Quaternion& e, double t, double h, Rates w) {
    const Quaternion k1 = quaternion_derivative(e, w(t));
    const Quaternion k2 = quaternion_derivative(e + 0.5 * h * k1, w(t + 0.5 * h));
    const Quaternion k3 = quaternion_derivative(e + 0.5 * h * k2, w(t + 0.5 * h));
    const Quaternion k4 = quaternion_derivative(e + h * k3, w(t + h));
    return e + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}
}  // namespace

TEST(Quaternion, dcm_from_quaternion_equals_R1R2R3_at_random_attitudes) {
    // §9.4 oracle: C_BE(eta(Phi,Theta,Psi)) = R1(Phi) R2(Theta) R3(Psi) to 1e-14 (a few ulp of
    // entries of size 1 after ~10 flops). Also the transpose of rotation.hpp's body->earth DCM.
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> ang(-kPi, kPi), pitch(-0.5 * kPi, 0.5 * kPi);
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
        const EulerAngles e{ang(gen), pitch(gen), ang(gen)};
        const Matrix3d c = dcm_earth_to_body(quaternion_from_euler(e));
        worst = std::max(worst, (c - r1(e.phi) * r2(e.theta) * r3(e.psi)).cwiseAbs().maxCoeff());
        EXPECT_LT((c - dcm_body_to_earth(e).transpose()).cwiseAbs().maxCoeff(), 1e-14);
    }
    EXPECT_LT(worst, 1e-14);
}

TEST(Quaternion, euler_round_trip_recovers_angles_away_from_gimbal_lock) {
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> ang(-3.1, 3.1), pitch(-1.5, 1.5);
    for (int i = 0; i < 1000; ++i) {
        const EulerAngles e{ang(gen), pitch(gen), ang(gen)};
        const EulerAngles b = euler_from_quaternion(quaternion_from_euler(e));
        // asin near |Theta| = 1.5 amplifies rounding by 1/cos(1.5) ~ 14: 1e-12 is ample.
        EXPECT_NEAR(b.phi, e.phi, 1e-12);
        EXPECT_NEAR(b.theta, e.theta, 1e-12);
        EXPECT_NEAR(b.psi, e.psi, 1e-12);
    }
}

TEST(Quaternion, euler_outputs_reproduce_the_attitude_at_and_near_90deg_pitch) {
    // Gimbal lock: Phi and Psi are not separately defined, but nothing is NaN and the returned angles
    // give back the same C_BE. The spec's atan2 forms alone fail this (0.17-0.73 error in C_BE
    // entries at Theta = 90 deg exactly: atan2 of two rounding-level numbers).
    // Bound 1e-7: in the lock branch (cTheta < 1e-7) lumping Phi into Psi costs O(cTheta); outside
    // it atan2 of entries of size cTheta costs eps/cTheta < 2e-9.
    for (double dtheta : {0.0, 1e-12, 1e-9, 3e-8, 1e-6, 1e-4}) {
        for (double sign : {1.0, -1.0}) {
            for (double phi : {0.0, 0.3, -1.0, 2.5}) {
                const EulerAngles e{phi, sign * (0.5 * kPi - dtheta), 0.7};
                const Quaternion eta = quaternion_from_euler(e);
                const EulerAngles b = euler_from_quaternion(eta);
                EXPECT_NEAR(b.theta, e.theta, 1e-14);  // atan2 form: rounding-level near 90 deg
                EXPECT_TRUE(std::isfinite(b.phi) && std::isfinite(b.psi));
                EXPECT_LT((dcm_earth_to_body(quaternion_from_euler(b)) - dcm_earth_to_body(eta)).cwiseAbs().maxCoeff(), 1e-7)
                    << dtheta << " " << sign << " " << phi;
                const Vector3d rates = euler_rates(eta, Vector3d(0.1, 0.5, 0.2));
                EXPECT_TRUE(rates.allFinite());
                EXPECT_TRUE(quaternion_derivative(eta, Vector3d(0.1, 0.5, 0.2)).allFinite());
            }
        }
    }
}

TEST(Quaternion, normalisation_term_drives_norm_to_one) {
    // d|eta|^2/dt = 2 k_n (1 - |eta|^2)|eta|^2: the rate terms are skew and do not change the norm.
    const Quaternion eta = 1.01 * quaternion_from_euler({0.2, -0.4, 1.1});
    const Quaternion d = quaternion_derivative(eta, Vector3d(0.3, -0.2, 0.5), 1.0);
    const double n2 = eta.squaredNorm();
    EXPECT_NEAR(2.0 * eta.dot(d), 2.0 * (1.0 - n2) * n2, 1e-14);
    EXPECT_LT(2.0 * eta.dot(d), 0.0);  // shrinking towards 1
}

TEST(Quaternion, propagation_agrees_with_euler_rate_propagation) {
    // §9.4 oracle (P): 5 s of RK4 at 1 ms, rates up to 0.3 rad/s; prototype agreement 2.5e-15 rad.
    // Both integrate the same attitude ODE; each has RK4 error ~ (w h)^4 w T ~ 1e-13 at most, so
    // the bound is 1e-12 rad (measured ~1e-15).
    auto w = [](double t) { return Vector3d(0.3 * std::sin(1.3 * t), 0.2 + 0.1 * std::cos(0.7 * t), -0.25 * std::sin(0.4 * t + 1.0)); };
    EulerAngles e{0.1, -0.2, 0.3};
    Quaternion eta = quaternion_from_euler(e);
    const double h = 1e-3;
    Vector3d y(e.phi, e.theta, e.psi);
    auto f = [&](double t, const Vector3d& a) { return euler_rates_from_body_rates({a[0], a[1], a[2]}, w(t)); };
    for (int i = 0; i < 5000; ++i) {
        const double t = i * h;
        const Vector3d k1 = f(t, y), k2 = f(t + 0.5 * h, y + 0.5 * h * k1), k3 = f(t + 0.5 * h, y + 0.5 * h * k2),
                       k4 = f(t + h, y + h * k3);
        y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        eta = normalized(rk4_quaternion(eta, t, h, w));
    }
    const EulerAngles b = euler_from_quaternion(eta);
    EXPECT_NEAR(b.phi, y[0], 1e-12);
    EXPECT_NEAR(b.theta, y[1], 1e-12);
    EXPECT_NEAR(b.psi, y[2], 1e-12);
    std::printf("[ measured ] quaternion vs Euler propagation: %.2e %.2e %.2e rad\n",
                b.phi - y[0], b.theta - y[1], b.psi - y[2]);
}

TEST(Quaternion, loop_at_constant_pitch_rate_flies_through_90deg_and_returns) {
    // Issue: "ours must fly through" Theta = 90 deg. q = 0.5 rad/s for 2 pi/0.5 s is one loop.
    // RK4 at 1 ms: error ~ (q h)^4 q T / 120 ~ 1e-15 per unit; the bound 1e-10 allows rounding
    // accumulation over 12566 steps. A full 360 deg rotation maps eta to -eta (double cover), so the
    // attitude (C_BE, Euler angles) returns, not the sign of eta.
    const EulerAngles start{0.0, 0.0, 0.4};
    Quaternion eta = quaternion_from_euler(start);
    const Matrix3d c0 = dcm_earth_to_body(eta);
    const double q = 0.5, period = 2.0 * kPi / q;
    const int n = 12568;  // divisible by 4: the vertical (t = pi/(2q)) falls on step n/4
    const double h = period / n;
    double max_theta = -10.0;
    bool finite = true;
    for (int i = 0; i < n; ++i) {
        eta = normalized(rk4_quaternion(eta, i * h, h, [&](double) { return Vector3d(0.0, q, 0.0); }));
        const EulerAngles e = euler_from_quaternion(eta);
        finite = finite && std::isfinite(e.phi) && std::isfinite(e.theta) && std::isfinite(e.psi) && eta.allFinite();
        max_theta = std::max(max_theta, e.theta);
    }
    EXPECT_TRUE(finite);
    EXPECT_NEAR(max_theta, 0.5 * kPi, 1e-9);  // sat exactly on the vertical
    EXPECT_LT((dcm_earth_to_body(eta) - c0).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((eta + quaternion_from_euler(start)).norm(), 1e-10);  // eta -> -eta after 360 deg
    const EulerAngles end = euler_from_quaternion(eta);
    EXPECT_NEAR(end.theta, 0.0, 1e-10);
    EXPECT_NEAR(end.psi, 0.4, 1e-10);
    EXPECT_NEAR(end.phi, 0.0, 1e-10);
}

TEST(Quaternion, steady_turn_rates_keep_roll_and_pitch_constant) {
    // §9.4 oracle (thesis (5.7)-(5.9)): p = -Psi_dot sTheta, q = Psi_dot cTheta sPhi,
    // r = Psi_dot cTheta cPhi gives Phi_dot = Theta_dot = 0 and the heading rate Psi_dot.
    const double psid = 0.2, phi = 0.5, theta = 0.1;
    const Vector3d w(-psid * std::sin(theta), psid * std::cos(theta) * std::sin(phi), psid * std::cos(theta) * std::cos(phi));
    Quaternion eta = quaternion_from_euler({phi, theta, 0.0});
    const Vector3d er = euler_rates(eta, w);
    EXPECT_NEAR(er[0], 0.0, 1e-15);
    EXPECT_NEAR(er[1], 0.0, 1e-15);
    EXPECT_NEAR(er[2], psid, 1e-15);
    // Integrated for one full turn (2 pi/0.2 s) the quaternion holds Phi and Theta.
    const double h = 1e-3;
    const int n = static_cast<int>(std::round(2.0 * kPi / psid / h));
    for (int i = 0; i < n; ++i) eta = normalized(rk4_quaternion(eta, i * h, h, [&](double) { return w; }));
    const EulerAngles e = euler_from_quaternion(eta);
    EXPECT_NEAR(e.phi, phi, 1e-10);
    EXPECT_NEAR(e.theta, theta, 1e-10);
}
