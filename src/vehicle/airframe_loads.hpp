#pragma once
// What every helicopter component (main rotor, tail rotor, stabiliser, fin, fuselage) reads and
// returns at one instant, so the vehicle can sum them (helicopter-model-spec.md §1.1-1.2, §2.2).
// Body axes B at the cg: x forward, y starboard, z down; SI units.
#include <Eigen/Dense>

namespace rotorsim::vehicle {

using Vec3 = Eigen::Vector3d;

struct AirframeState {
    Vec3 velocity_air = Vec3::Zero();  // V_a = (u, v, w) - C_BE V_wind: cg velocity relative to the air
    Vec3 omega = Vec3::Zero();         // body angular velocity (p, q, r)
    Vec3 cg = Vec3::Zero();            // r_cg from the airframe reference point O, body axes (§1.2)
    double density = 1.225;            // air density at the current altitude, kg/m^3 (§3)
    double speed_of_sound = 340.294;   // m/s (§3)
};

// A force and a moment about the cg, body axes.
struct Loads {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero();

    Loads& operator+=(const Loads& o) {
        force += o.force;
        moment += o.moment;
        return *this;
    }
    // A force acting at `point` (from O, body axes), plus a couple `moment`, seen at the cg.
    static Loads at(const Vec3& point, const Vec3& cg, const Vec3& force, const Vec3& moment = Vec3::Zero()) {
        return {force, moment + (point - cg).cross(force)};
    }
};

// Velocity of a point fixed to the airframe relative to the air (§1.2: V_c = V_a + omega x d_c).
inline Vec3 point_velocity(const AirframeState& s, const Vec3& point) {
    return s.velocity_air + s.omega.cross(point - s.cg);
}

}  // namespace rotorsim::vehicle
