#pragma once
// Frames and Euler angles, stated once for the whole project (Padfield, "Helicopter Flight
// Dynamics", ch. 3; same convention in the ship model):
//   earth axes NED : x north, y east, z down;
//   body axes FRD  : x forward, y starboard (right), z down;
//   Euler 3-2-1    : from earth to body rotate psi about z, then theta about the new y, then phi
//                    about the new x. phi > 0 right (starboard) wing/side down, theta > 0 nose up,
//                    psi > 0 nose to the right (east of north).
//   R = R_z(psi) R_y(theta) R_x(phi) maps body-axis components to earth-axis components:
//   v_earth = R v_body.
//   Body rates (p, q, r) are the components of the body angular velocity in body axes.
// The Euler-rate relations are singular at theta = +-90 deg (cos theta = 0); callers stay away.
#include <Eigen/Dense>

namespace rotorsim::math {

struct EulerAngles {
    double phi = 0.0;    // roll, rad
    double theta = 0.0;  // pitch, rad
    double psi = 0.0;    // yaw (heading), rad
};

// Direction-cosine matrix body -> earth, R = R_z(psi) R_y(theta) R_x(phi).
Eigen::Matrix3d dcm_body_to_earth(const EulerAngles& e);

// (p, q, r) from (phi_dot, theta_dot, psi_dot):
//   p = phi_dot - psi_dot sin(theta)
//   q = theta_dot cos(phi) + psi_dot cos(theta) sin(phi)
//   r = -theta_dot sin(phi) + psi_dot cos(theta) cos(phi)
Eigen::Vector3d body_rates_from_euler_rates(const EulerAngles& e, const Eigen::Vector3d& euler_rates);

// (phi_dot, theta_dot, psi_dot) from (p, q, r), the inverse of the above.
Eigen::Vector3d euler_rates_from_body_rates(const EulerAngles& e, const Eigen::Vector3d& body_rates);

// (p_dot, q_dot, r_dot): time derivative of body_rates_from_euler_rates along a trajectory with
// Euler rates `euler_rates` and Euler accelerations `euler_accelerations`.
Eigen::Vector3d body_angular_acceleration(const EulerAngles& e, const Eigen::Vector3d& euler_rates,
                                          const Eigen::Vector3d& euler_accelerations);

// Skew-symmetric matrix [w x], so that skew(w) v = w x v.
Eigen::Matrix3d skew(const Eigen::Vector3d& w);

}  // namespace rotorsim::math
