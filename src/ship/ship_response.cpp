#include "ship/ship_response.hpp"

#include <cmath>
#include <numbers>

namespace rotorsim::ship {

namespace {
double sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
// sin(s)/s with its series near 0.
double sinc(double s) { return std::abs(s) < 1e-4 ? 1.0 - s * s / 6.0 : std::sin(s) / s; }
// 3 (sin s - s cos s) / s^3 with its series near 0 (-> 1).
double pitch_shape(double s) {
    if (std::abs(s) < 1e-2) {
        const double s2 = s * s;
        return 1.0 - s2 / 10.0 + s2 * s2 / 280.0;
    }
    return 3.0 * (std::sin(s) - s * std::cos(s)) / (s * s * s);
}
}  // namespace

double encounter_frequency(double omega, double beta, double speed, double gravity) {
    return omega - omega * omega * speed * std::cos(beta) / gravity;
}

ShipResponse::ShipResponse(const ShipHullData& hull, double speed, double gravity)
    : hull_(hull), speed_(speed), g_(gravity) {}

ResponseAmplitudeOperators ShipResponse::at(double omega, double beta) const {
    using namespace std::complex_literals;
    ResponseAmplitudeOperators out;
    const double k = omega * omega / g_;
    const double cb = std::cos(beta), sb = std::sin(beta);
    const double we = encounter_frequency(omega, beta, speed_, g_);
    out.encounter_frequency = we;
    double alpha = we / omega;
    if (std::abs(alpha) < 1e-6) alpha = alpha < 0.0 ? -1e-6 : 1e-6;

    const double L = hull_.length, T = hull_.draught;
    const double B = hull_.block_coefficient * hull_.beam;
    const double ke = std::abs(k * cb);
    const double sigma = 0.5 * ke * L;
    const double a2 = alpha * alpha;
    const double A = 2.0 * std::sin(0.5 * k * B * a2) * std::exp(-k * T * a2);
    const double f = std::hypot(1.0 - k * T, A * A / (k * B * a2 * alpha));
    const double kappa = std::exp(-ke * T);
    const double slope = ke * pitch_shape(sigma);  // G / (kappa f)
    const double F = kappa * f * sinc(sigma);
    const double G = kappa * f * slope;
    const std::complex<double> D(1.0 - 2.0 * k * T * a2, sgn(alpha) * A * A / (k * B * a2));

    out.h[heave] = F / D;
    out.h[pitch] = -1i * sgn(cb) * G / D;

    const double rho = we / (2.0 * std::numbers::pi / hull_.roll_period);
    out.h[roll] = 1i * hull_.roll_effective_slope * k * sb /
                  std::complex<double>(1.0 - rho * rho, 2.0 * hull_.roll_damping_ratio * rho);

    const double att = std::exp(-0.5 * k * T);
    out.h[surge] = -1i * cb * att * sinc(sigma);
    out.h[sway] = -1i * sb * att;
    out.h[yaw] = -hull_.yaw_factor * sb * sgn(cb) * att * slope;
    return out;
}

}  // namespace rotorsim::ship
