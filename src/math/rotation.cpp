#include "math/rotation.hpp"

#include <cmath>

namespace rotorsim::math {

Eigen::Matrix3d dcm_body_to_earth(const EulerAngles& e) {
    const double cf = std::cos(e.phi), sf = std::sin(e.phi);
    const double ct = std::cos(e.theta), st = std::sin(e.theta);
    const double cp = std::cos(e.psi), sp = std::sin(e.psi);
    Eigen::Matrix3d r;
    r << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,
         ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,
         -st,     sf * ct,                cf * ct;
    return r;
}

Eigen::Vector3d body_rates_from_euler_rates(const EulerAngles& e, const Eigen::Vector3d& d) {
    const double cf = std::cos(e.phi), sf = std::sin(e.phi);
    const double ct = std::cos(e.theta), st = std::sin(e.theta);
    return {d.x() - d.z() * st,
            d.y() * cf + d.z() * ct * sf,
            -d.y() * sf + d.z() * ct * cf};
}

Eigen::Vector3d euler_rates_from_body_rates(const EulerAngles& e, const Eigen::Vector3d& w) {
    const double cf = std::cos(e.phi), sf = std::sin(e.phi);
    const double ct = std::cos(e.theta), st = std::sin(e.theta);
    const double a = w.y() * sf + w.z() * cf;  // q sin(phi) + r cos(phi)
    return {w.x() + a * st / ct, w.y() * cf - w.z() * sf, a / ct};
}

Eigen::Vector3d body_angular_acceleration(const EulerAngles& e, const Eigen::Vector3d& d,
                                          const Eigen::Vector3d& dd) {
    const double cf = std::cos(e.phi), sf = std::sin(e.phi);
    const double ct = std::cos(e.theta), st = std::sin(e.theta);
    const double fd = d.x(), td = d.y(), pd = d.z();
    const double fdd = dd.x(), tdd = dd.y(), pdd = dd.z();
    return {fdd - pdd * st - pd * td * ct,
            tdd * cf - td * fd * sf + pdd * ct * sf - pd * td * st * sf + pd * fd * ct * cf,
            -tdd * sf - td * fd * cf + pdd * ct * cf - pd * td * st * cf - pd * fd * ct * sf};
}

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
    Eigen::Matrix3d s;
    s << 0.0, -w.z(), w.y(),
         w.z(), 0.0, -w.x(),
         -w.y(), w.x(), 0.0;
    return s;
}

}  // namespace rotorsim::math
