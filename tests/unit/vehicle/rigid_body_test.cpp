// Tests of the 6-DOF rigid body (src/vehicle/rigid_body.hpp), helicopter-model-spec.md §9.1-9.4.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <span>
#include "model/model.hpp"

#include "math/atmosphere.hpp"
#include "math/quaternion.hpp"
#include "vehicle/rigid_body.hpp"

using namespace rotorsim;
using vehicle::Loads;
using vehicle::MassProperties;
using vehicle::RigidBody;
using vehicle::Vec3;

namespace {
using State = std::array<double, RigidBody::state_size>;

const MassProperties kPuma{5805.0, 9638.0, 33240.0, 25889.0, 2226.0};  // spec §11
const MassProperties kBo105{2200.0, 1433.0, 4973.0, 4099.0, 660.0};    // spec §11, CHOICE 25

State rk4(const RigidBody& b, const State& x, const Loads& l, double h) {
    State k1, k2, k3, k4, y;
    auto f = [&](const State& s, State& d) { b.derivatives(s, l, d); };
    f(x, k1);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = x[i] + 0.5 * h * k1[i];
    f(y, k2);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = x[i] + 0.5 * h * k2[i];
    f(y, k3);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = x[i] + h * k3[i];
    f(y, k4);
    State out;
    for (std::size_t i = 0; i < y.size(); ++i) out[i] = x[i] + h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    math::Quaternion eta(out[6], out[7], out[8], out[9]);
    eta.normalize();  // after each accepted step (§9.2)
    for (int i = 0; i < 4; ++i) out[6 + i] = eta[i];
    return out;
}
}  // namespace

TEST(RigidBody, free_fall_level_accelerates_down_at_g0) {
    // §9.4 oracle: no loads, Phi = Theta = 0 -> w_dot = g0 exactly; z_E_dot = w.
    const RigidBody b(kBo105);
    State x, d;
    RigidBody::make_state(Vec3(0, 0, 3.0), Vec3::Zero(), {0.0, 0.0, 1.2}, Vec3(0, 0, -100.0), x);
    b.derivatives(x, Loads{}, d);
    EXPECT_NEAR(d[RigidBody::kU], 0.0, 1e-15);
    EXPECT_NEAR(d[RigidBody::kV], 0.0, 1e-15);
    EXPECT_NEAR(d[RigidBody::kW], math::g0, 1e-14);
    EXPECT_NEAR(d[RigidBody::kZ], 3.0, 1e-14);
    for (std::size_t i = RigidBody::kP; i <= RigidBody::kEta3; ++i) EXPECT_EQ(d[i], 0.0);
}

TEST(RigidBody, free_fall_trajectory_is_the_parabola) {
    // Pitched 30 deg, rolled 20 deg, no loads: the earth velocity grows as g0 t downwards, the
    // position follows z = z0 + v0 t + g0 t^2/2. RK4 integrates a quadratic exactly: 1e-9 m after
    // 3 s is rounding only.
    const RigidBody b(kPuma);
    State x;
    RigidBody::make_state(Vec3(20.0, 0, 0), Vec3::Zero(), {0.35, 0.52, -0.7}, Vec3::Zero(), x);
    const Vec3 v0_e = math::dcm_earth_to_body(math::Quaternion(x[6], x[7], x[8], x[9])).transpose() * Vec3(20.0, 0, 0);
    const double h = 0.01;
    for (int i = 0; i < 300; ++i) x = rk4(b, x, Loads{}, h);
    const double t = 3.0;
    EXPECT_NEAR(x[RigidBody::kX], v0_e.x() * t, 1e-9);
    EXPECT_NEAR(x[RigidBody::kY], v0_e.y() * t, 1e-9);
    EXPECT_NEAR(x[RigidBody::kZ], v0_e.z() * t + 0.5 * math::g0 * t * t, 1e-9);
}

TEST(RigidBody, gravity_in_body_axes_follows_pitch_and_roll) {
    const RigidBody b(kBo105);
    const math::EulerAngles e{0.3, 0.2, 2.0};
    const Vec3 g = b.gravity_body(math::dcm_earth_to_body(math::quaternion_from_euler(e)));
    // Padfield: g_B = g0 (-sTheta, cTheta sPhi, cTheta cPhi), independent of heading.
    EXPECT_NEAR(g.x(), -math::g0 * std::sin(0.2), 1e-14);
    EXPECT_NEAR(g.y(), math::g0 * std::cos(0.2) * std::sin(0.3), 1e-14);
    EXPECT_NEAR(g.z(), math::g0 * std::cos(0.2) * std::cos(0.3), 1e-14);
}

TEST(RigidBody, equations_of_motion_match_newton_euler_in_vector_form) {
    // Independent form of §9.1: m(V_dot + w x V) = F + m g_B and I w_dot + w x (I w) = M with the
    // full tensor [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz]. Random states and loads; 1e-12 relative is
    // rounding of terms ~1e5.
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const auto& mp : {kPuma, kBo105}) {
        const RigidBody b(mp);
        const Eigen::Matrix3d I = vehicle::inertia_tensor(mp);
        for (int k = 0; k < 100; ++k) {
            const Vec3 v(60 * u(gen), 20 * u(gen), 10 * u(gen)), w(u(gen), u(gen), u(gen));
            const Vec3 f(1e4 * u(gen), 1e4 * u(gen), 5e4 * u(gen)), m(1e4 * u(gen), 3e4 * u(gen), 1e4 * u(gen));
            const Vec3 g(u(gen), u(gen), 9.0);
            const Vec3 a = b.linear_acceleration(v, w, f, g);
            const Vec3 wd = b.angular_acceleration(w, m);
            EXPECT_LT((mp.mass * (a + w.cross(v)) - f - mp.mass * g).norm(), 1e-12 * f.norm() + 1e-9);
            EXPECT_LT((I * wd + w.cross(I * w) - m).norm(), 1e-12 * (m.norm() + (w.cross(I * w)).norm()));
        }
    }
}

TEST(RigidBody, torque_free_spin_with_Ixz_conserves_angular_momentum_and_energy) {
    // §9.4 oracle: spin about x with Ixz != 0 (Puma, Ixz = 2226): x is not principal, the body wobbles
    // (r becomes nonzero), yet H_E = C_BE^T I w and T = w.Iw/2 stay constant. RK4 at 1 ms for 20 s:
    // error ~ (|w| h)^4 |w| T ~ 1e-11 relative; bound 1e-9.
    const RigidBody b(kPuma);
    State x;
    RigidBody::make_state(Vec3::Zero(), Vec3(2.0, 0.05, 0.0), {0.1, -0.2, 0.3}, Vec3::Zero(), x);
    const Eigen::Matrix3d I = vehicle::inertia_tensor(kPuma);
    auto energy = [&](const State& s) { const Vec3 w(s[3], s[4], s[5]); return 0.5 * w.dot(I * w); };
    const Vec3 h0 = b.angular_momentum_earth(x);
    const double e0 = energy(x);
    double max_r = 0.0;
    for (int i = 0; i < 20000; ++i) {
        x = rk4(b, x, Loads{}, 1e-3);
        max_r = std::max(max_r, std::abs(x[RigidBody::kR]));
    }
    EXPECT_GT(max_r, 0.05);  // the product of inertia does couple roll into yaw (test can fail)
    EXPECT_LT((b.angular_momentum_earth(x) - h0).norm() / h0.norm(), 1e-9);
    EXPECT_NEAR(energy(x) / e0, 1.0, 1e-9);
}

TEST(RigidBody, roll_moment_with_Ixz_produces_yaw_acceleration_of_padfield_sign) {
    // Ixz > 0: a pure rolling moment L gives r_dot = Ixz L/Delta (> 0 for L > 0), p_dot = Izz L/Delta.
    const RigidBody b(kBo105);
    const Vec3 wd = b.angular_acceleration(Vec3::Zero(), Vec3(1000.0, 0, 0));
    const double delta = 1433.0 * 4099.0 - 660.0 * 660.0;
    EXPECT_NEAR(wd.x(), 4099.0 * 1000.0 / delta, 1e-14);
    EXPECT_NEAR(wd.z(), 660.0 * 1000.0 / delta, 1e-14);
    EXPECT_EQ(wd.y(), 0.0);
}

TEST(RigidBody, position_rate_is_earth_velocity_and_wind_changes_only_air_velocity) {
    // §9.3: r_E_dot = C_BE^T (u, v, w) with the inertial velocity; V_a = V - C_BE V_wind (§1.1).
    const RigidBody b(kBo105);
    State x, d;
    const math::EulerAngles e{0.0, 0.0, 0.5 * std::numbers::pi};  // heading east
    RigidBody::make_state(Vec3(30.0, 0, 0), Vec3::Zero(), e, Vec3::Zero(), x);
    b.derivatives(x, Loads{}, d);
    EXPECT_NEAR(d[RigidBody::kX], 0.0, 1e-13);
    EXPECT_NEAR(d[RigidBody::kY], 30.0, 1e-13);
    const Eigen::Matrix3d c = math::dcm_earth_to_body(math::quaternion_from_euler(e));
    const Vec3 va = vehicle::air_velocity(Vec3(30.0, 0, 0), c, Vec3(0, 10.0, 0));  // 10 m/s wind to the east
    EXPECT_NEAR(va.x(), 20.0, 1e-13);  // tail wind
    EXPECT_NEAR(va.y(), 0.0, 1e-13);
}

TEST(RigidBody, rejects_non_physical_mass_properties) {
    EXPECT_THROW(RigidBody(MassProperties{0.0, 1, 1, 1, 0}), rotorsim::model::ModelError);
    EXPECT_THROW(RigidBody(MassProperties{1.0, 1, -1, 1, 0}), rotorsim::model::ModelError);
    EXPECT_THROW(RigidBody(MassProperties{1.0, 1, 1, 1, 1.5}), rotorsim::model::ModelError);    // Delta < 0
    EXPECT_THROW(RigidBody(MassProperties{1.0, 1, 5, 1, 0}), rotorsim::model::ModelError);      // triangle
    EXPECT_NO_THROW(RigidBody{kPuma});
}
