#include "rotor/rigid_rotor.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "model/model.hpp"

namespace rotorsim::rotor {

namespace {

constexpr double kPi = std::numbers::pi;

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n from the Chebyshev guess).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
    x.assign(n, 0.0);
    w.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
        double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1.0, p1 = 0.0;
            for (int k = 1; k <= n; ++k) {
                const double p2 = p1;
                p1 = p0;
                p0 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p2) / k;
            }
            dp = n * (z * p0 - p1) / (z * z - 1.0);
            const double dz = p0 / dp;
            z -= dz;
            if (std::fabs(dz) < 1e-16) break;
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
}

void fail(const std::string& field, const std::string& why) {
    throw model::ModelError("rigid rotor: " + field + " " + why);
}

}  // namespace

void validate(const RigidRotorParameters& p) {
    if (p.blade_count < 2 || p.blade_count > 12) fail("blades", "must be 2..12");
    if (!(p.radius > 0 && p.radius < 50)) fail("radius", "must be in (0, 50) m");
    if (!(p.rotor_speed > 0 && std::isfinite(p.rotor_speed))) fail("speed", "must be > 0 rad/s");
    if (!(p.root_cutout >= 0 && p.root_cutout < p.radius)) fail("root_cutout", "must be in [0, radius)");
    if (!(p.root_chord > 0 && p.tip_chord > 0 && p.root_chord < p.radius && p.tip_chord < p.radius))
        fail("root_chord/tip_chord", "must be > 0 and smaller than the radius");
    if (!(std::fabs(p.twist) < kPi / 2)) fail("twist", "must be within +-90 deg");
    if (p.radial_points < 1 || p.radial_points > 48) fail("radial_points", "must be 1..48");
    if (p.azimuth_points < 4 || p.azimuth_points > 360 || p.azimuth_points % 4 != 0)
        fail("azimuth_points", "must be a multiple of 4 in 4..360 (a 90 deg rotation maps the grid onto itself)");
}

RigidRotor::RigidRotor(const RigidRotorParameters& p) : p_(p) {
    validate(p_);
    std::vector<double> x, w;
    gauss_legendre(p_.radial_points, x, w);
    const double half = 0.5 * (p_.radius - p_.root_cutout), mid = 0.5 * (p_.radius + p_.root_cutout);
    for (int i = 0; i < p_.radial_points; ++i) {
        const double r = mid + half * x[i];
        r_.push_back(r);
        weight_.push_back(half * w[i]);
        const double f = (r - p_.root_cutout) / (p_.radius - p_.root_cutout);
        chord_.push_back(p_.root_chord + f * (p_.tip_chord - p_.root_chord));
    }
    for (int k = 0; k < p_.azimuth_points; ++k) {
        const double psi = 2.0 * kPi * k / p_.azimuth_points;
        sin_psi_.push_back(std::sin(psi));
        cos_psi_.push_back(std::cos(psi));
    }
    // Exact zeros at the quarter points keep the 90 deg symmetry of the grid exact in floating point.
    for (int k = 0; k < p_.azimuth_points; k += p_.azimuth_points / 4) {
        sin_psi_[k] = std::round(sin_psi_[k]);
        cos_psi_[k] = std::round(cos_psi_[k]);
    }
}

double RigidRotor::disc_area() const { return kPi * p_.radius * p_.radius; }

double RigidRotor::solidity() const {
    double area = 0.0;
    for (std::size_t j = 0; j < r_.size(); ++j) area += chord_[j] * weight_[j];
    return p_.blade_count * area / disc_area();
}

RigidRotorLoads RigidRotor::loads(const RigidRotorInput& in) const {
    const double omega = p_.rotor_speed, tip = omega * p_.radius;
    double fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0;
    for (std::size_t k = 0; k < sin_psi_.size(); ++k) {
        const double s = sin_psi_[k], c = cos_psi_[k];
        const double ut0 = in.u * s + in.v * c;
        const double rate_s = in.p * s + in.q * c;
        const double harmonic = tip * (in.lambda1s * s + in.lambda1c * c) / p_.radius;  // per metre of r
        const double theta_cyc = in.theta0 + in.theta1s * s + in.theta1c * c;
        for (std::size_t j = 0; j < r_.size(); ++j) {
            const double r = r_[j];
            const double ut = ut0 + (omega - in.r) * r;
            const double up = in.axial_inflow + (harmonic - rate_s) * r;
            const double phi = math::accurate_atan2(up, ut);  // std::atan2 to a few 1e-16 rad, 3x cheaper
            const double theta = theta_cyc + p_.twist * r / p_.radius;
            const double u2 = ut * ut + up * up;
            if (!(u2 > 0.0)) continue;  // an element at rest in the air carries nothing
            const auto coeff = section_coefficients(p_.section, theta - phi, 0.0);
            const double q = 0.5 * in.density * u2 * chord_[j] * weight_[j];
            const double lift = q * coeff.lift, drag = q * coeff.drag;
            const double inv_u = 1.0 / std::sqrt(u2), cphi = ut * inv_u, sphi = up * inv_u;
            const double fn = lift * cphi - drag * sphi;   // normal, up (spec §4.6, beta = 0)
            const double ft = -(lift * sphi + drag * cphi);  // along the motion
            fx += ft * s;
            fy += ft * c;
            fz -= fn;
            mx -= r * fn * s;
            my -= r * fn * c;
            mz -= r * ft;
        }
    }
    const double scale = static_cast<double>(p_.blade_count) / static_cast<double>(sin_psi_.size());
    RigidRotorLoads out;
    out.force[0] = fx * scale;
    out.force[1] = fy * scale;
    out.force[2] = fz * scale;
    out.moment[0] = mx * scale;
    out.moment[1] = my * scale;
    out.moment[2] = mz * scale;
    return out;
}

}  // namespace rotorsim::rotor
