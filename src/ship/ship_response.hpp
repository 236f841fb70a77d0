#pragma once
// Closed-form response amplitude operators (RAOs) of a ship at forward speed in one regular wave
// (note sections 2.3, 3.4-3.6, 6.1, 6.3).
//
// Frames and signs (stated once; tested in tests/unit/ship):
//  * Motions are about the mean (seakeeping) position of the CG, in the ship's axes x forward,
//    y starboard: surge eta1 (+forward), sway eta2 (+starboard), heave eta3 (+UP, note 6.1),
//    roll eta4 (+starboard down), pitch eta5 (+bow up), yaw eta6 (+bow to starboard).
//  * beta: direction in which the wave travels, measured from the ship's x axis towards starboard:
//    0 following seas, 180 deg head seas, +90 deg waves travelling to starboard (coming from port).
//  * A complex RAO H_n gives eta_n(t) = Re{a H_n exp(i Phi)} for the wave elevation at the CG
//    zeta_CG(t) = Re{a exp(i Phi)}, Phi = omega_e t + epsilon, with the SIGNED encounter frequency
//      omega_e = omega - omega^2 U cos(beta) / g    (P: MSS encounter.m, Lloyd 1989),
//    negative when the ship overtakes the waves (the phase then runs backwards; never |omega_e|).
//
// Heave and pitch: Jensen, Mansour & Olsen (2004) homogeneous box of length L, draught T and breadth
// Cb B0 (P via MSS waveresponse345.m and NetSSE), with k = omega^2/g, alpha = omega_e/omega
// (|alpha| >= 1e-6), k_e = |k cos beta|, sigma = k_e L / 2, B = Cb B0:
//    A = 2 sin(k B alpha^2 / 2) exp(-k T alpha^2)
//    f = sqrt((1 - k T)^2 + (A^2 / (k B alpha^3))^2),  kappa = exp(-k_e T)
//    F = kappa f sin(sigma)/sigma,  G = kappa f 24 (sin sigma - sigma cos sigma) / (k_e^2 L^3)
//    D = 1 - 2 k T alpha^2 + i sgn(alpha) A^2 / (k B alpha^2)
//    H3 = F / D,  H5 = -i sgn(cos beta) G / D      (signs D in the note; long waves: H3 -> 1,
//                                                    H5 -> -i k cos beta, the surface slope)
// Roll (effective wave slope, second order; E): H4 = i r k sin beta / (1 - rho^2 + 2 i zeta rho),
//    rho = omega_e / omega_phi, omega_phi = 2 pi / T_phi.  Long waves: H4 -> i r k sin beta.
// Surge, sway, yaw (particle-following estimates, E; note 3.6):
//    H1 = -i cos beta exp(-k T/2) sin(sigma)/sigma,  H2 = -i sin beta exp(-k T/2),
//    H6 = -c_psi sin beta sgn(cos beta) exp(-k T/2) G/(kappa f).
#include <array>
#include <complex>

#include "ship/type22_data.hpp"

namespace rotorsim::ship {

// Standard acceleration of gravity, m/s^2 (P: CGPM 1901, ISO 80000-3).
inline constexpr double standard_gravity = 9.80665;

// omega_e = omega - omega^2 U cos(beta) / g, rad/s (signed).
double encounter_frequency(double omega, double beta, double speed, double gravity = standard_gravity);

struct ResponseAmplitudeOperators {
    double encounter_frequency = 0.0;  // rad/s, signed
    // surge, sway, heave(up) in m/m; roll, pitch, yaw in rad/m.
    std::array<std::complex<double>, 6> h{};
};

enum Dof { surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5 };

class ShipResponse {
public:
    ShipResponse(const ShipHullData& hull, double speed, double gravity = standard_gravity);
    // RAOs for a wave of absolute frequency omega (rad/s, > 0) travelling at beta relative to the ship.
    ResponseAmplitudeOperators at(double omega, double beta) const;

private:
    ShipHullData hull_;
    double speed_, g_;
};

}  // namespace rotorsim::ship
