#pragma once
// One-sided wave spectra S(omega) in m^2 s/rad, omega in rad/s (note section 2.1).
//
//   Pierson-Moskowitz / Bretschneider / ITTC two-parameter, in Hs and omega_p = 2 pi / Tp:
//     S_PM(w) = (5/16) Hs^2 wp^4 w^-5 exp(-(5/4) (wp/w)^4)        (P: waveresponse-python, frydom,
//     MSS waveSpectrum.m). Its energy below w is exactly m0 exp(-1.25 (wp/w)^4) (D).
//   JONSWAP (DNV form):
//     S_J(w) = c (1 - 0.287 ln gamma) S_PM(w) gamma^r,  r = exp(-(w - wp)^2 / (2 s^2 wp^2)),
//     s = 0.07 for w <= wp, 0.09 for w > wp, gamma = 3.3 by default (P, same sources).
//     The DNV factor alone leaves Hm0 = 1.001 Hs for gamma = 3.3 (D); here c renormalises the
//     spectrum numerically so that its integral is exactly Hs^2 / 16 (then 4 sqrt(m0) = Hs).
//
// The cumulative energy fraction F(w) is tabulated once (Simpson's rule per interval, 40,000 nodes on
// [0.35 wp, 10 wp], with the PM closed form for the two tails) and inverted by interpolation;
// the wave components are drawn through the inverse (see wave_components.hpp).
#include <vector>

namespace rotorsim::ship {

enum class SpectrumShape { pierson_moskowitz = 0, jonswap = 1 };

class WaveSpectrum {
public:
    // Requires hs >= 0, tp > 0, gamma >= 1 (gamma is used only by JONSWAP); throws
    // std::invalid_argument otherwise (the model validates its parameters before this).
    WaveSpectrum(SpectrumShape shape, double significant_wave_height, double peak_period,
                 double jonswap_gamma = 3.3);

    SpectrumShape shape() const { return shape_; }
    double significant_wave_height() const { return hs_; }
    double peak_period() const { return tp_; }
    double peak_frequency() const { return wp_; }
    double jonswap_gamma() const { return gamma_; }

    // S(w), m^2 s/rad, renormalised (integral over 0..inf = Hs^2 / 16).
    double density(double omega) const;
    // The formula before renormalisation (for JONSWAP includes the DNV factor).
    double formula_density(double omega) const;
    // m0 = Hs^2 / 16, m^2.
    double zeroth_moment() const { return hs_ * hs_ / 16.0; }
    // The factor c applied to the formula (1 up to rounding for PM).
    double normalisation() const { return normalisation_; }

    // Fraction of m0 at frequencies below omega (0..1).
    double energy_fraction_below(double omega) const;
    // Inverse of energy_fraction_below for u in [0, 1): the frequency below which the fraction u of
    // the energy lies, limited to [min_frequency(), max_frequency()]. The limit at 10 wp moves the
    // 0.0125 % of the energy above it (PM, D) onto 10 wp.
    double frequency_at_energy_fraction(double u) const;
    double min_frequency() const { return 0.35 * wp_; }
    double max_frequency() const { return 10.0 * wp_; }

private:
    // Shape factor g(w) multiplying the unit-energy PM shape (1 for PM).
    double shape_factor(double omega) const;
    // Simpson's rule for the unit-energy shape over [a, b] (one interval).
    double simpson(double a, double b) const;
    // Unit-energy PM shape 5 wp^4 w^-5 exp(-1.25 (wp/w)^4), 1/(rad/s).
    double unit_pm(double omega) const;

    SpectrumShape shape_;
    double hs_, tp_, wp_, gamma_;
    double normalisation_ = 1.0;
    std::vector<double> omega_;       // table nodes
    std::vector<double> cumulative_;  // energy fraction below omega_[i] (normalised)
};

}  // namespace rotorsim::ship
