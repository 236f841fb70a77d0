#pragma once
// 6-DOF rigid body on a flat, non-rotating earth (helicopter-model-spec.md §9): body axes at the
// cg, full inertia with I_xz (I_xy = I_yz = 0), quaternion attitude (§9.2), NED position (§9.3).
//
// State (13 doubles, this order; RigidBody::k* are the indices inside the block):
//   u, v, w        inertial cg velocity, body axes [m/s]
//   p, q, r        body angular velocity [rad/s]
//   eta0..eta3     quaternion E -> B (math/quaternion.hpp)
//   x_E, y_E, z_E  cg position, earth axes (NED) [m]; altitude h = -z_E
// Usage, per derivative evaluation (spec §2.2):
//   C_BE = math::dcm_earth_to_body(eta);                // step 2
//   AirframeState s{air_velocity(uvw, C_BE, wind_E), pqr, r_cg, rho, a};   // V_a for the components
//   Loads total = main_rotor + tail_rotor + stabiliser + fin + fuselage;  // all at the cg (step 4)
//   body.derivatives(x, total, xdot);                  // step 5: u..r, eta, position derivatives
// The angular accelerations (xdot[kP..kR]) then go to the flap equations (step 6).
// After each accepted step: renormalise the quaternion (math::normalized).
// No heap allocation; everything is fixed-size.
#include <cstddef>
#include <span>

#include <Eigen/Dense>

#include "math/atmosphere.hpp"
#include "math/quaternion.hpp"
#include "vehicle/airframe_loads.hpp"

namespace rotorsim::vehicle {

// Mass properties, constant during a run (spec §9.1). I_xz = ∫ x z dm (Padfield sign: Bo105 +660,
// Puma +2226 kg m^2), so the inertia tensor is [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz].
struct MassProperties {
    double mass = 0.0;  // kg
    double Ixx = 0.0;   // kg m^2
    double Iyy = 0.0;
    double Izz = 0.0;
    double Ixz = 0.0;
};

// Full inertia tensor about the cg, body axes.
Eigen::Matrix3d inertia_tensor(const MassProperties& m);

// V_a = (u, v, w) - C_BE V_wind,E (spec §1.1).
inline Vec3 air_velocity(const Vec3& velocity_body, const Eigen::Matrix3d& c_be, const Vec3& wind_earth) {
    return velocity_body - c_be * wind_earth;
}

class RigidBody {
public:
    static constexpr std::size_t kU = 0, kV = 1, kW = 2, kP = 3, kQ = 4, kR = 5;
    static constexpr std::size_t kEta0 = 6, kEta1 = 7, kEta2 = 8, kEta3 = 9;
    static constexpr std::size_t kX = 10, kY = 11, kZ = 12;
    static constexpr std::size_t state_size = 13;

    // Throws model::ModelError for m <= 0, any I <= 0, Ixx Izz - Ixz^2 <= 0, or inertias that
    // violate the triangle inequalities of a physical body.
    explicit RigidBody(const MassProperties& m, double gravity = math::g0, double k_n = 1.0);

    const MassProperties& mass_properties() const { return m_; }

    // (u_dot, v_dot, w_dot) of §9.1: F/m + g_B + (r v - q w, p w - r u, q u - p v).
    Vec3 linear_acceleration(const Vec3& velocity, const Vec3& omega, const Vec3& force,
                             const Vec3& gravity_body) const;
    // (p_dot, q_dot, r_dot) of §9.1 (Euler's equations with I_xz).
    Vec3 angular_acceleration(const Vec3& omega, const Vec3& moment) const;
    // g_B = C_BE (0, 0, g0).
    Vec3 gravity_body(const Eigen::Matrix3d& c_be) const { return c_be.col(2) * g_; }

    // All 13 derivatives from the 13 states and the total loads at the cg (body axes).
    void derivatives(std::span<const double, state_size> x, const Loads& total,
                     std::span<double, state_size> xdot) const;

    // Angular momentum about the cg in earth axes, C_BE^T I omega (conserved without moments).
    Vec3 angular_momentum_earth(std::span<const double, state_size> x) const;

    // Initial state block from velocity, rates, Euler attitude and position.
    static void make_state(const Vec3& velocity, const Vec3& omega, const math::EulerAngles& attitude,
                           const Vec3& position, std::span<double, state_size> x);

private:
    MassProperties m_;
    double g_;
    double k_n_;
    double inv_delta_;  // 1/(Ixx Izz - Ixz^2)
};

}  // namespace rotorsim::vehicle
