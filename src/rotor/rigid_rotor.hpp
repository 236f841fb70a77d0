#pragma once
// A rigid (non-flapping) blade-element rotor averaged over one revolution: the "level-1" rotor of
// the ducted-fan paper (seed 002 §3.2: rigid blades, steady blade aerodynamics, loads from
// integration over the span, no tip loss because the duct is an end plate).
//
// Everything here is in the rotor frame R of helicopter-model-spec.md §1.4 (the rotor turns
// anticlockwise seen from above; a clockwise rotor enters with its velocities mirrored by the
// caller): hub velocities (u_R, v_R, w_R) relative to the air, body rates (p_R, q_R, r_R), blade
// pitch theta = theta0 + theta1s sin psi + theta1c cos psi + theta_tw r/R, inflow (positive down
// through the disc) v(r, psi) = v_axial + Omega r (lambda1s sin psi + lambda1c cos psi), where
// v_axial is the axial through-flow at the disc (induced velocity minus w_R).
//
// The element velocities are the spec's §4.3 with beta = 0, e = 0:
//   U_T = u_R sin psi + v_R cos psi + (Omega - r_R) r
//   U_P = v(r, psi) - r (p_R sin psi + q_R cos psi)
// and the element forces and moments its §4.6; with no hinge the hub moments are transmitted.
// Blades: chord linear in r from root_chord at the root cut-out to tip_chord at R.
// Quadrature: Gauss-Legendre in r, the uniform rule in azimuth (exact for the trigonometric
// polynomials of degree < azimuth_points that the loads of a linear section are). The mean over a
// revolution is the mean over azimuth times the blade count: a rigid rotor's N_b/rev loads are
// not resolved (the seed's rotor is quasi-steady).
#include <array>
#include <vector>

#include "rotor/blade_section_aerodynamics.hpp"
#include "math/accurate_atan2.hpp"

namespace rotorsim::rotor {

struct RigidRotorParameters {
    int blade_count = 3;
    double radius = 0.5;          // R, m
    double rotor_speed = 324.6;   // Omega, rad/s (> 0; the sense is the caller's mirror)
    double root_cutout = 0.05;    // r0, m
    double root_chord = 0.10;     // c at r0, m
    double tip_chord = 0.10;      // c at R, m
    double twist = 0.0;           // theta_tw, rad per R, linear, referred to the shaft axis
    SectionPolar section{};
    int radial_points = 8;        // Gauss-Legendre points over [r0, R] (1..48)
    int azimuth_points = 16;      // uniform azimuths over one revolution (a multiple of 4, >= 4)
};

// Validates the parameters (throws model::ModelError naming the field).
void validate(const RigidRotorParameters& p);

struct RigidRotorInput {
    double u = 0, v = 0, w = 0;          // hub velocity relative to the air, R frame, m/s
    double p = 0, q = 0, r = 0;          // body rates, R frame, rad/s
    double theta0 = 0, theta1s = 0, theta1c = 0;  // rad
    double axial_inflow = 0;             // v_axial = induced velocity - w_R, m/s (> 0 down through the disc)
    double lambda1s = 0, lambda1c = 0;   // first-harmonic inflow, on Omega R
    double density = 1.225;              // kg/m^3
};

struct RigidRotorLoads {
    double force[3] = {0, 0, 0};   // aerodynamic force on the rotor, R frame, N (thrust = -force[2])
    double moment[3] = {0, 0, 0};  // about the hub centre, R frame, N m (moment[2] = torque Q, > 0 absorbs)
    double thrust() const { return -force[2]; }
    double torque() const { return moment[2]; }
};

class RigidRotor {
public:
    explicit RigidRotor(const RigidRotorParameters& p);
    const RigidRotorParameters& parameters() const { return p_; }
    RigidRotorLoads loads(const RigidRotorInput& in) const;
    double disc_area() const;     // pi R^2 (the duct's section), m^2
    double solidity() const;      // N_b (blade area) / (pi R^2)

private:
    RigidRotorParameters p_;
    std::vector<double> r_, weight_, chord_;   // radial stations, weights (dr), chords
    std::vector<double> sin_psi_, cos_psi_;
};

}  // namespace rotorsim::rotor
