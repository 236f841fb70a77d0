#include "ship/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotorsim::ship {

namespace {
constexpr int table_nodes = 40000;
// Fraction of the unit PM energy below omega: exp(-1.25 (wp/omega)^4) (D, closed form).
double pm_fraction_below(double wp, double omega) {
    const double x = wp / omega;
    return std::exp(-1.25 * x * x * x * x);
}
}  // namespace

WaveSpectrum::WaveSpectrum(SpectrumShape shape, double hs, double tp, double gamma)
    : shape_(shape), hs_(hs), tp_(tp), wp_(0.0), gamma_(gamma) {
    if (!(hs >= 0.0) || !std::isfinite(hs)) throw std::invalid_argument("WaveSpectrum: Hs must be >= 0");
    if (!(tp > 0.0) || !std::isfinite(tp)) throw std::invalid_argument("WaveSpectrum: Tp must be > 0");
    if (shape == SpectrumShape::jonswap && (!(gamma >= 1.0) || !std::isfinite(gamma)))
        throw std::invalid_argument("WaveSpectrum: JONSWAP gamma must be >= 1");
    wp_ = 2.0 * std::numbers::pi / tp;

    // Tabulate the cumulative shape energy on [w_lo, w_hi]; tails from the PM closed form times the
    // constant far-field JONSWAP factor (gamma^r = 1 to double precision there: r < 1e-18).
    const double w_lo = min_frequency(), w_hi = max_frequency();
    const double far_factor = shape_ == SpectrumShape::jonswap ? 1.0 - 0.287 * std::log(gamma_) : 1.0;
    omega_.resize(table_nodes);
    cumulative_.resize(table_nodes);
    const double h = (w_hi - w_lo) / (table_nodes - 1);
    double cum = far_factor * pm_fraction_below(wp_, w_lo);
    omega_[0] = w_lo;
    cumulative_[0] = cum;
    for (int i = 1; i < table_nodes; ++i) {
        const double w = (i == table_nodes - 1) ? w_hi : w_lo + i * h;
        cum += simpson(omega_[i - 1], w);
        omega_[i] = w;
        cumulative_[i] = cum;
    }
    const double total = cum + far_factor * (1.0 - pm_fraction_below(wp_, w_hi));
    normalisation_ = 1.0 / total;
    for (double& c : cumulative_) c *= normalisation_;
}

double WaveSpectrum::unit_pm(double w) const {
    if (w <= 0.0) return 0.0;
    const double x = wp_ / w;
    const double x4 = x * x * x * x;
    return 5.0 * x4 / w * std::exp(-1.25 * x4);
}

double WaveSpectrum::shape_factor(double w) const {
    if (shape_ != SpectrumShape::jonswap) return 1.0;
    const double s = w <= wp_ ? 0.07 : 0.09;
    const double d = (w - wp_) / (s * wp_);
    const double r = std::exp(-0.5 * d * d);
    return (1.0 - 0.287 * std::log(gamma_)) * std::pow(gamma_, r);
}

double WaveSpectrum::simpson(double a, double b) const {
    const double m = 0.5 * (a + b);
    auto f = [this](double w) { return unit_pm(w) * shape_factor(w); };
    return (b - a) / 6.0 * (f(a) + 4.0 * f(m) + f(b));
}

double WaveSpectrum::formula_density(double w) const {
    return zeroth_moment() * unit_pm(w) * shape_factor(w);
}

double WaveSpectrum::density(double w) const { return normalisation_ * formula_density(w); }

double WaveSpectrum::energy_fraction_below(double w) const {
    const double far_factor = shape_ == SpectrumShape::jonswap ? 1.0 - 0.287 * std::log(gamma_) : 1.0;
    if (w <= 0.0) return 0.0;
    if (w <= omega_.front()) return normalisation_ * far_factor * pm_fraction_below(wp_, w);
    if (w >= omega_.back())
        return 1.0 - normalisation_ * far_factor * (1.0 - pm_fraction_below(wp_, w));
    const auto it = std::upper_bound(omega_.begin(), omega_.end(), w);
    const std::size_t i = static_cast<std::size_t>(it - omega_.begin());
    return cumulative_[i - 1] + normalisation_ * simpson(omega_[i - 1], w);
}

double WaveSpectrum::frequency_at_energy_fraction(double u) const {
    if (u <= cumulative_.front()) return omega_.front();
    if (u >= cumulative_.back()) return omega_.back();
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
    const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());
    const double c0 = cumulative_[i - 1], c1 = cumulative_[i];
    const double a = c1 > c0 ? (u - c0) / (c1 - c0) : 0.0;
    const double lo = omega_[i - 1], hi = omega_[i];
    double w = lo + a * (hi - lo);
    // Two Newton steps on F(w) = u inside the node interval (linear interpolation alone leaves an
    // error of ~1e-7 in u; F is smooth and increasing, so Newton converges quadratically).
    for (int it = 0; it < 2; ++it) {
        const double f = normalisation_ * unit_pm(w) * shape_factor(w);
        if (!(f > 0.0)) break;
        w = std::clamp(w - (energy_fraction_below(w) - u) / f, lo, hi);
    }
    return w;
}

}  // namespace rotorsim::ship
