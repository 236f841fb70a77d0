// Tests of the Euler 3-2-1 frames (src/math/rotation.hpp): NED earth axes, FRD body axes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "math/rotation.hpp"

using namespace rotorsim::math;
namespace {
constexpr double deg = std::numbers::pi / 180.0;

// A smooth attitude trajectory with all three angles moving.
EulerAngles trajectory(double t) {
    return {0.3 * std::sin(0.7 * t + 0.2), 0.2 * std::cos(1.1 * t), 1.0 + 0.5 * std::sin(0.4 * t)};
}
Eigen::Vector3d as_vector(const EulerAngles& e) { return {e.phi, e.theta, e.psi}; }
}  // namespace

TEST(Rotation, dcm_is_a_proper_rotation) {
    const Eigen::Matrix3d r = dcm_body_to_earth({0.3, -0.4, 2.0});
    EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
}

TEST(Rotation, heading_90_deg_points_the_nose_east) {
    const Eigen::Vector3d x = dcm_body_to_earth({0.0, 0.0, 90 * deg}) * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(x.x(), 0.0, 1e-15);
    EXPECT_NEAR(x.y(), 1.0, 1e-15);
    EXPECT_NEAR(x.z(), 0.0, 1e-15);
}

TEST(Rotation, positive_pitch_raises_the_nose_and_positive_roll_lowers_the_starboard_side) {
    // z is down: nose up means the body x axis has a negative earth z component.
    const Eigen::Vector3d x = dcm_body_to_earth({0.0, 10 * deg, 0.0}) * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(x.z(), -std::sin(10 * deg), 1e-15);
    const Eigen::Vector3d y = dcm_body_to_earth({10 * deg, 0.0, 0.0}) * Eigen::Vector3d::UnitY();
    EXPECT_NEAR(y.z(), std::sin(10 * deg), 1e-15);
}

TEST(Rotation, dcm_equals_the_product_of_elementary_rotations) {
    // Second method: R = Rz(psi) Ry(theta) Rx(phi) built from Eigen's AngleAxis.
    const EulerAngles e{0.3, -0.4, 2.0};
    const Eigen::Matrix3d ref = (Eigen::AngleAxisd(e.psi, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(e.theta, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(e.phi, Eigen::Vector3d::UnitX())).toRotationMatrix();
    EXPECT_LT((dcm_body_to_earth(e) - ref).norm(), 1e-14);
}

TEST(Rotation, euler_rate_relations_are_inverse_of_each_other) {
    const EulerAngles e{0.3, -0.4, 2.0};
    const Eigen::Vector3d d(0.1, -0.2, 0.3);
    const Eigen::Vector3d back = euler_rates_from_body_rates(e, body_rates_from_euler_rates(e, d));
    EXPECT_LT((back - d).norm(), 1e-15);
}

TEST(Rotation, body_rates_reproduce_the_derivative_of_the_dcm) {
    // Kinematics: dR/dt = R [w x]. Central difference with h = 1e-5 s: truncation ~ h^2 |R'''| ~ 1e-10.
    const double t = 0.8, h = 1e-5;
    const Eigen::Matrix3d rdot =
        (dcm_body_to_earth(trajectory(t + h)) - dcm_body_to_earth(trajectory(t - h))) / (2 * h);
    const Eigen::Vector3d d = (as_vector(trajectory(t + h)) - as_vector(trajectory(t - h))) / (2 * h);
    const EulerAngles e = trajectory(t);
    const Eigen::Matrix3d expected = dcm_body_to_earth(e) * skew(body_rates_from_euler_rates(e, d));
    EXPECT_LT((rdot - expected).norm(), 1e-8);
}

TEST(Rotation, body_angular_acceleration_is_the_derivative_of_the_body_rates) {
    // Analytic Euler rates/accelerations of the trajectory; central difference of (p, q, r), h = 1e-4 s.
    auto rates = [](double t) {
        return Eigen::Vector3d(0.3 * 0.7 * std::cos(0.7 * t + 0.2), -0.2 * 1.1 * std::sin(1.1 * t),
                               0.5 * 0.4 * std::cos(0.4 * t));
    };
    auto accels = [](double t) {
        return Eigen::Vector3d(-0.3 * 0.49 * std::sin(0.7 * t + 0.2), -0.2 * 1.21 * std::cos(1.1 * t),
                               -0.5 * 0.16 * std::sin(0.4 * t));
    };
    const double t = 1.3, h = 1e-4;
    const Eigen::Vector3d wdot_fd = (body_rates_from_euler_rates(trajectory(t + h), rates(t + h)) -
                                     body_rates_from_euler_rates(trajectory(t - h), rates(t - h))) / (2 * h);
    const Eigen::Vector3d wdot = body_angular_acceleration(trajectory(t), rates(t), accels(t));
    EXPECT_LT((wdot - wdot_fd).norm(), 1e-7);
}
