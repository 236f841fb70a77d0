// Wave spectra and sea-state table (src/ship/wave_spectrum.hpp, src/ship/sea_state.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ship/sea_state.hpp"
#include "ship/wave_spectrum.hpp"

using namespace rotorsim::ship;
namespace {
// Independent quadrature of the n-th spectral moment (n <= 2): midpoint rule in x = ln(omega) over
// omega = 0.02 wp .. 1e4 wp with 300,000 points (the integrands are smooth in ln omega). Outside
// the range: below, exp(-1.25 * 0.02^-4) = 0; above, the omega^-5 tail leaves a fraction
// < 5 / (2 * 1e8) / 1.98 = 1.3e-8 of m2 (less of m0, m1).
double moment(const WaveSpectrum& s, int n) {
    const double wp = s.peak_frequency();
    const double a = std::log(0.02 * wp), b = std::log(1e4 * wp);
    const int m = 300000;
    const double h = (b - a) / m;
    double sum = 0.0;
    for (int i = 0; i < m; ++i) {
        const double w = std::exp(a + (i + 0.5) * h);
        sum += s.density(w) * std::pow(w, n) * w * h;
    }
    return sum;
}
}  // namespace

// Bales (1983) North Atlantic mean Hs / most probable Tp per WMO code (note section 1.4, T);
// SS0 -> Hs = 0 exactly; SS1 -> Tp = 5 sqrt(Hs) (D).
TEST(SeaState, codes_map_to_the_bales_north_atlantic_values) {
    const double hs[] = {0.0, 0.05, 0.3, 0.88, 1.88, 3.25, 5.0, 7.5, 11.5, 14.0};
    const double tp[] = {0.0, 1.118, 7.5, 7.5, 8.8, 9.7, 12.4, 15.0, 16.4, 20.0};
    for (int c = 0; c <= 9; ++c) {
        EXPECT_EQ(bales_north_atlantic_sea_state(c).significant_wave_height, hs[c]);
        EXPECT_NEAR(bales_north_atlantic_sea_state(c).peak_period, tp[c], 5e-4);
    }
    EXPECT_THROW(bales_north_atlantic_sea_state(10), std::out_of_range);
    EXPECT_THROW(bales_north_atlantic_sea_state(-1), std::out_of_range);
}

// The PM/Bretschneider formula in (Hs, wp) equals MSS's A w^-5 exp(-B w^-4) with A = 487 Hs^2/T0^4,
// B = 1949/T0^4 (note 2.1). The MSS constants are rounded ((5/16)(2 pi)^4 = 487.05,
// (5/4)(2 pi)^4 = 1948.18), so the forms differ by at most |487.05/487 - 1| + 0.82/(T0 w)^4
// (relative), which is the tolerance used.
TEST(WaveSpectrum, pierson_moskowitz_matches_the_mss_modal_period_form) {
    const double hs = 3.25, tp = 9.7;
    const WaveSpectrum s(SpectrumShape::pierson_moskowitz, hs, tp);
    for (double w : {0.5, 0.65, 0.8, 1.0}) {
        const double mss = 487.0 * hs * hs / std::pow(tp, 4) * std::pow(w, -5) * std::exp(-1949.0 / std::pow(tp, 4) / std::pow(w, 4));
        EXPECT_NEAR(s.density(w) / mss, 1.0, 1.1e-4 + 0.82 / std::pow(tp * w, 4));
    }
}

// m0 = Hs^2/16 for both shapes (JONSWAP by renormalisation). Quadrature error < 1e-7 relative.
TEST(WaveSpectrum, zeroth_moment_equals_hs_squared_over_16) {
    for (auto shape : {SpectrumShape::pierson_moskowitz, SpectrumShape::jonswap}) {
        const WaveSpectrum s(shape, 3.25, 9.7);
        EXPECT_NEAR(moment(s, 0) / (3.25 * 3.25 / 16.0), 1.0, 1e-6);
    }
}

// The DNV JONSWAP factor (1 - 0.287 ln gamma) alone gives Hm0 = 1.001 Hs for gamma = 3.3 (note 2.1,
// D, printed to 4 digits: tolerance 5e-4), so the renormalisation factor is 1/1.001^2.
TEST(WaveSpectrum, jonswap_renormalisation_corrects_the_dnv_factor) {
    const WaveSpectrum s(SpectrumShape::jonswap, 3.25, 9.7, 3.3);
    EXPECT_NEAR(1.0 / std::sqrt(s.normalisation()), 1.001, 5e-4);
    EXPECT_NE(s.normalisation(), 1.0);
    EXPECT_NEAR(WaveSpectrum(SpectrumShape::pierson_moskowitz, 3.25, 9.7).normalisation(), 1.0, 1e-9);
}

// Mean period T1 = 2 pi m0/m1: 0.772 Tp (PM) and 0.834 Tp (JONSWAP gamma 3.3) (note 1.3, D from
// numerical moments, printed to 3 digits: tolerance 5e-4 Tp). Checks the JONSWAP shape
// (peak enhancement and sigma) independently of the table used to draw frequencies.
TEST(WaveSpectrum, mean_period_ratios_match_the_note) {
    const double tp = 9.7;
    const WaveSpectrum pm(SpectrumShape::pierson_moskowitz, 3.25, tp), js(SpectrumShape::jonswap, 3.25, tp);
    EXPECT_NEAR(2 * std::numbers::pi * moment(pm, 0) / moment(pm, 1) / tp, 0.772, 5e-4);
    EXPECT_NEAR(2 * std::numbers::pi * moment(js, 0) / moment(js, 1) / tp, 0.834, 5e-4);
}

// PM moments in closed form (D, here: substitute x = (wp/w)^4 in the integral):
// m_n = m0 wp^n 1.25^(n/4) Gamma(1 - n/4). T1/Tp = 1/(1.25^0.25 Gamma(0.75)) = 0.77173 and
// Tz/Tp = 1/sqrt(1.25^0.5 Gamma(0.5)) = 0.71037. (The note prints Tz = 0.711 Tp, 6e-4 high, probably
// from a truncated numerical integral; MSS uses 0.710.) Tolerance 2e-7: quadrature range (1.3e-8) and
// midpoint error.
TEST(WaveSpectrum, pierson_moskowitz_moments_match_the_closed_form) {
    const WaveSpectrum pm(SpectrumShape::pierson_moskowitz, 3.25, 9.7);
    const double m0 = pm.zeroth_moment(), wp = pm.peak_frequency();
    for (int n : {1, 2}) {
        const double exact = m0 * std::pow(wp, n) * std::pow(1.25, n / 4.0) * std::tgamma(1.0 - n / 4.0);
        EXPECT_NEAR(moment(pm, n) / exact, 1.0, 2e-7);
    }
}

// The tabulated cumulative energy of PM equals the closed form exp(-1.25 (wp/w)^4) (note 2.1, D)
// to the Simpson error (< 1e-12), and the inverse reproduces the note's equal-energy bin edges for
// Tp = 9.7 s, N = 8: 0.570, 0.631, 0.688, 0.751, 0.827, 0.935, 1.133 rad/s (printed to 3 digits).
TEST(WaveSpectrum, pierson_moskowitz_energy_fraction_matches_the_closed_form) {
    const WaveSpectrum s(SpectrumShape::pierson_moskowitz, 3.25, 9.7);
    const double wp = s.peak_frequency();
    for (double w : {0.3, 0.5, 0.6, 0.65, 0.7, 0.9, 1.5, 3.0, 5.0, 8.0}) {
        EXPECT_NEAR(s.energy_fraction_below(w), std::exp(-1.25 * std::pow(wp / w, 4)), 1e-8);
    }
    const double edges[] = {0.570, 0.631, 0.688, 0.751, 0.827, 0.935, 1.133};
    for (int i = 1; i <= 7; ++i) EXPECT_NEAR(s.frequency_at_energy_fraction(i / 8.0), edges[i - 1], 5e-4);
}

TEST(WaveSpectrum, inverse_energy_fraction_round_trips_for_jonswap) {
    const WaveSpectrum s(SpectrumShape::jonswap, 5.0, 12.4);
    for (double u : {0.001, 0.1, 0.3, 0.5, 0.7, 0.95, 0.999}) {
        EXPECT_NEAR(s.energy_fraction_below(s.frequency_at_energy_fraction(u)), u, 1e-9);
    }
    // Limited to 10 wp: everything above the fraction below 10 wp maps to 10 wp.
    EXPECT_EQ(s.frequency_at_energy_fraction(1.0 - 1e-12), s.max_frequency());
}
