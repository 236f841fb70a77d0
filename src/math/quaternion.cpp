#include "math/quaternion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rotorsim::math {

Eigen::Matrix3d dcm_earth_to_body(const Quaternion& h) {
    const double e0 = h[0], e1 = h[1], e2 = h[2], e3 = h[3];
    Eigen::Matrix3d c;
    c << e0 * e0 + e1 * e1 - e2 * e2 - e3 * e3, 2.0 * (e1 * e2 + e0 * e3), 2.0 * (e1 * e3 - e0 * e2),
         2.0 * (e1 * e2 - e0 * e3), e0 * e0 - e1 * e1 + e2 * e2 - e3 * e3, 2.0 * (e2 * e3 + e0 * e1),
         2.0 * (e1 * e3 + e0 * e2), 2.0 * (e2 * e3 - e0 * e1), e0 * e0 - e1 * e1 - e2 * e2 + e3 * e3;
    return c;
}

Quaternion quaternion_derivative(const Quaternion& h, const Eigen::Vector3d& w, double k_n) {
    const double p = w.x(), q = w.y(), r = w.z();
    const double e0 = h[0], e1 = h[1], e2 = h[2], e3 = h[3];
    const double k = k_n * (1.0 - h.squaredNorm());
    return {0.5 * (-p * e1 - q * e2 - r * e3) + k * e0,
            0.5 * (p * e0 + r * e2 - q * e3) + k * e1,
            0.5 * (q * e0 - r * e1 + p * e3) + k * e2,
            0.5 * (r * e0 + q * e1 - p * e2) + k * e3};
}

Quaternion quaternion_from_euler(const EulerAngles& e) {
    const double cf = std::cos(0.5 * e.phi), sf = std::sin(0.5 * e.phi);
    const double ct = std::cos(0.5 * e.theta), st = std::sin(0.5 * e.theta);
    const double cp = std::cos(0.5 * e.psi), sp = std::sin(0.5 * e.psi);
    return {cf * ct * cp + sf * st * sp,
            sf * ct * cp - cf * st * sp,
            cf * st * cp + sf * ct * sp,
            cf * ct * sp - sf * st * cp};
}

EulerAngles euler_from_quaternion(const Quaternion& h) {
    const double e0 = h[0], e1 = h[1], e2 = h[2], e3 = h[3];
    // C_BE entries (unit eta): c13 = -sTheta, c11 = cTheta cPsi, c12 = cTheta sPsi,
    // c23 = cTheta sPhi, c33 = cTheta cPhi, c21, c22 as in dcm_earth_to_body.
    const double s_theta = std::clamp(2.0 * (e0 * e2 - e1 * e3), -1.0, 1.0);
    const double c11 = 1.0 - 2.0 * (e2 * e2 + e3 * e3), c12 = 2.0 * (e0 * e3 + e1 * e2);
    const double c_theta = std::hypot(c11, c12);
    EulerAngles e;
    // atan2 instead of the spec's asin: identical for unit eta, but accurate to rounding near
    // +-90 deg, where asin(1 - x) loses half the digits.
    e.theta = std::atan2(s_theta, c_theta);
    if (c_theta > 1e-7) {
        e.phi = std::atan2(2.0 * (e0 * e1 + e2 * e3), 1.0 - 2.0 * (e1 * e1 + e2 * e2));
        e.psi = std::atan2(c12, c11);
    } else {
        // Gimbal lock: only Phi - Psi (Theta = +90 deg) or Phi + Psi (Theta = -90 deg) is defined;
        // c23, c33, c11, c12 are all ~cTheta and their atan2 is rounding noise. Report Phi = 0 and put
        // the defined combination in Psi: c21 = sin(Phi -+ Psi) * (+-1), c22 = cos(Phi -+ Psi).
        const double c21 = 2.0 * (e1 * e2 - e0 * e3), c22 = e0 * e0 - e1 * e1 + e2 * e2 - e3 * e3;
        e.phi = 0.0;
        e.psi = s_theta > 0.0 ? -std::atan2(c21, c22) : std::atan2(-c21, c22);
    }
    return e;
}

Eigen::Vector3d euler_rates(const Quaternion& eta, const Eigen::Vector3d& omega) {
    EulerAngles e = euler_from_quaternion(eta);
    constexpr double kLimit = 0.5 * std::numbers::pi - 1e-9;
    e.theta = std::clamp(e.theta, -kLimit, kLimit);
    return euler_rates_from_body_rates(e, omega);
}

}  // namespace rotorsim::math
