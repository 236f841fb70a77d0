#pragma once
// Attitude quaternion eta = (eta0, eta1, eta2, eta3) rotating earth axes E (NED) into body axes B
// (FRD), helicopter-model-spec.md §9.2. Named eta so that q stays the pitch rate. Same Euler 3-2-1
// convention as math/rotation.hpp (Padfield ch. 3): a_B = C_BE a_E, C_BE = R1(phi) R2(theta) R3(psi)
// = dcm_body_to_earth(e)^T.
// Usage, per derivative evaluation:
//   C_BE = dcm_earth_to_body(eta);                   // gravity g_B = C_BE (0,0,g0), wind, position
//   eta_dot = quaternion_derivative(eta, omega);     // includes k_n (1 - |eta|^2) eta, k_n = 1/s
// after each accepted integrator step: eta = normalized(eta) (spec §9.2).
// Outputs: euler_from_quaternion(eta) (no singularity; Theta = +-90 deg is fine);
//          euler_rates(eta, omega) (output only; singular at Theta = +-90 deg, guarded there).
// Initial state: quaternion_from_euler({phi, theta, psi}).
// eta and -eta are the same attitude (double cover): a full 360 deg rotation maps eta to -eta.
#include <Eigen/Dense>

#include "math/rotation.hpp"

namespace rotorsim::math {

using Quaternion = Eigen::Vector4d;  // (eta0, eta1, eta2, eta3), scalar first

// C_BE of §9.2 (earth -> body components). Exact for unit eta; for |eta| != 1 it is the spec's
// formula as printed (scaled by |eta|^2), so normalise between steps.
Eigen::Matrix3d dcm_earth_to_body(const Quaternion& eta);

// eta_dot = 1/2 Omega(p,q,r) eta + k_n (1 - |eta|^2) eta.
Quaternion quaternion_derivative(const Quaternion& eta, const Eigen::Vector3d& omega,
                                 double k_n = 1.0);

// Half-angle formulas of §9.2; unit norm by construction.
Quaternion quaternion_from_euler(const EulerAngles& e);

// Phi = atan2(2(e0e1+e2e3), 1-2(e1^2+e2^2)), Theta = asin(2(e0e2-e1e3)) (evaluated as the
// equivalent, better-conditioned atan2(2(e0e2-e1e3), cTheta)), Psi = atan2(2(e0e3+e1e2), 1-2(e2^2+e3^2)).
// Within cTheta < 1e-7 of Theta = +-90 deg (gimbal lock) Phi and Psi are not separately defined and
// the spec's atan2 forms return noise; there Phi = 0 and Psi carries the defined combination, so
// the returned angles always reproduce the attitude.
EulerAngles euler_from_quaternion(const Quaternion& eta);

// (Phi_dot, Theta_dot, Psi_dot) from body rates at attitude eta (outputs only). Uses
// euler_rates_from_body_rates of rotation.hpp; within 1e-9 rad of Theta = +-90 deg, Theta is held at
// +-(90 deg - 1e-9 rad) so the output stays finite (large, but not inf/NaN).
Eigen::Vector3d euler_rates(const Quaternion& eta, const Eigen::Vector3d& omega);

inline Quaternion normalized(const Quaternion& eta) { return eta / eta.norm(); }

}  // namespace rotorsim::math
