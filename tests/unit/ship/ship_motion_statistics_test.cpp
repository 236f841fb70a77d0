// Statistics of the ship-motion model against the spectrum its parameters ask for
// (note section 6.6): exactly (the variance of the generated sinusoids) and statistically (the
// sample RMS of a long run sampled directly from the model).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "ship/ship_motion_model.hpp"
#include "ship/ship_response.hpp"
#include "ship/wave_components.hpp"
#include "ship/wave_spectrum.hpp"
#include "test_angles.hpp"

using namespace rotorsim::ship;
namespace {
using rotorsim::test::kDeg;

ShipMotionModel default_model() {
    ShipMotionModel m;
    m.initialize(0.0);
    return m;
}

// Linear deck-vertical (up) complex amplitude of a component: A (H3 + x H5 - y H4).
std::complex<double> deck_vertical(const ShipMotionModel::ComponentTerm& t, double x, double y) {
    return {t.re[heave] + x * t.re[pitch] - y * t.re[roll], t.im[heave] + x * t.im[pitch] - y * t.im[roll]};
}

// A-priori standard deviation of the sample mean square (1/K) sum_k y(t_k)^2 of
// y = sum_i c_i cos(W_i t + phi_i) over K samples t_k = k dt, taken over the random phases
// (derived here: pairs i<j contribute c_i^2 c_j^2 (|I(W_i - W_j)|^2 + |I(W_i + W_j)|^2) / 2,
// each term c_i^4 |I(2 W_i)|^2 / 8, with I(d) = (1/K) sum_k exp(i d t_k)). Divided by the
// expected mean square sum c_i^2 / 2, it is the relative standard deviation of the sample variance.
double relative_sd_of_sample_variance(const std::vector<double>& c, const std::vector<double>& w, int k, double dt) {
    auto i2 = [k, dt](double d) {
        const double s = std::sin(0.5 * d * dt);
        if (std::abs(s) < 1e-300) return 1.0;
        const double r = std::sin(0.5 * k * d * dt) / (k * s);
        return r * r;
    };
    double var = 0.0, mean = 0.0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        mean += 0.5 * c[i] * c[i];
        var += std::pow(c[i], 4) * i2(2 * w[i]) / 8.0;
        for (std::size_t j = i + 1; j < c.size(); ++j)
            var += c[i] * c[i] * c[j] * c[j] * (i2(w[i] - w[j]) + i2(w[i] + w[j])) / 2.0;
    }
    return std::sqrt(var) / mean;
}
}  // namespace

// Exact identities of the discrete sea (D): component Hs = 4 sqrt(sum 1/2 A^2) = Hs asked for, and
// each expected RMS equals sqrt(sum 1/2 |A H|^2) recomputed here from the components' frequency and
// direction with a fresh ShipResponse (checks the bookkeeping of initialize()).
TEST(ShipMotionStatistics, expected_rms_is_the_exact_variance_of_the_generated_sinusoids) {
    for (int ss : {3, 5, 6}) {
        ShipMotionModel m;
        m.sea_state = ss;
        m.spectrum = ss == 6 ? 1 : 0;
        m.initialize(0.0);
        EXPECT_NEAR(m.component_significant_wave_height, m.used_significant_wave_height,
                    1e-12 * m.used_significant_wave_height);
        const ShipResponse resp(type22_batch2, m.ship_speed);
        double vh = 0, vr = 0, vp = 0, vdv = 0;
        for (const auto& t : m.components()) {
            const auto r = resp.at(t.frequency, t.direction);
            vh += 0.5 * std::norm(t.wave_amplitude * r.h[heave]);
            vr += 0.5 * std::norm(t.wave_amplitude * r.h[roll]);
            vp += 0.5 * std::norm(t.wave_amplitude * r.h[pitch]);
            const auto dz = t.wave_amplitude * (r.h[heave] + m.spot_x * r.h[pitch] - m.spot_y * r.h[roll]);
            vdv += 0.5 * std::norm(r.encounter_frequency * dz);
        }
        EXPECT_NEAR(m.expected_heave_rms, std::sqrt(vh), 1e-12);
        EXPECT_NEAR(m.expected_roll_rms, std::sqrt(vr), 1e-12);
        EXPECT_NEAR(m.expected_pitch_rms, std::sqrt(vp), 1e-12);
        EXPECT_NEAR(m.expected_deck_vertical_velocity_rms, std::sqrt(vdv), 1e-12);
    }
}

// Significant heave amplitude 2 sigma (and roll, pitch RMS) of the generated sea against the
// continuous directional spectrum the parameters ask for: sigma^2 = sum_m w_m integral S(w)
// |H(w, beta_m)|^2 dw over the same 15 cos^2 bins, frequency integral by Simpson on 20,000
// intervals over 0.35..10 wp. The discrete value differs only by the random placement of each
// component inside its equal-energy stratum (u = (j + v)/N, v ~ U[0, 1)). Over seeds its
// standard deviation is sqrt(sum_jm (w_m m0 / N)^2 Var_v |H|^2), with Var_v computed here by a
// 64-point midpoint rule in v for every stratum; the tolerance is 4 of those standard deviations
// plus the 0.0125 % of energy moved onto 10 wp by the frequency limit.
TEST(ShipMotionStatistics, significant_heave_amplitude_matches_the_continuous_spectrum) {
    ShipMotionModel m;  // SS5, PM, beta0 = -150 deg, U = 5 m/s
    m.initialize(0.0);
    const WaveSpectrum spec(SpectrumShape::pierson_moskowitz, 3.25, 9.7);
    const ShipResponse resp(type22_batch2, m.ship_speed);
    const int nbins = m.direction_count, nf = m.frequency_count;
    const double m0 = spec.zeroth_moment();
    double cont[3] = {}, sampling_var[3] = {};
    const int dofs[3] = {heave, roll, pitch};
    const double side = std::sin(m.relative_wave_direction) < 0 ? -1.0 : 1.0;
    for (int b = 0; b < nbins; ++b) {
        const double lo = -std::numbers::pi / 2 + b * std::numbers::pi / nbins, hi = lo + std::numbers::pi / nbins;
        const double wm = cos2_spreading_weight(lo, hi);
        const double beta = m.relative_wave_direction + side * 0.5 * (lo + hi);
        const double a = spec.min_frequency(), z = spec.max_frequency();
        const int n = 20000;
        const double h = (z - a) / n;
        for (int i = 0; i <= n; ++i) {
            const double w = a + i * h;
            const double sw = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            const auto r = resp.at(w, beta);
            for (int d = 0; d < 3; ++d) cont[d] += wm * sw * h / 3.0 * spec.density(w) * std::norm(r.h[dofs[d]]);
        }
        for (int j = 0; j < nf; ++j) {
            double s1[3] = {}, s2[3] = {};
            const int q = 64;
            for (int t = 0; t < q; ++t) {
                const double w = spec.frequency_at_energy_fraction((j + (t + 0.5) / q) / nf);
                const auto r = resp.at(w, beta);
                for (int d = 0; d < 3; ++d) {
                    const double hh = std::norm(r.h[dofs[d]]);
                    s1[d] += hh / q;
                    s2[d] += hh * hh / q;
                }
            }
            for (int d = 0; d < 3; ++d)
                sampling_var[d] += std::pow(wm * m0 / nf, 2) * std::max(0.0, s2[d] - s1[d] * s1[d]);
        }
    }
    const double disc[3] = {m.expected_heave_rms, m.expected_roll_rms, m.expected_pitch_rms};
    const char* names[3] = {"heave", "roll", "pitch"};
    for (int d = 0; d < 3; ++d) {
        const double var_tol = 4.0 * std::sqrt(sampling_var[d]) + 1.25e-4 * cont[d];
        std::printf("  %s: discrete RMS %.5f, continuous %.5f (rel. diff %+.3f %%), 1-sd of variance %.3f %%, tolerance %.3f %%\n",
                    names[d], disc[d], std::sqrt(cont[d]), 100 * (disc[d] / std::sqrt(cont[d]) - 1),
                    100 * std::sqrt(sampling_var[d]) / cont[d], 100 * var_tol / cont[d]);
        EXPECT_NEAR(disc[d] * disc[d], cont[d], var_tol) << names[d];
    }
    // The same check stated as significant heave amplitude 2 sigma (m).
    std::printf("  significant heave amplitude 2 sigma: %.4f m (continuous %.4f m)\n", 2 * disc[0], 2 * std::sqrt(cont[0]));
    const double var_tol = 4.0 * std::sqrt(sampling_var[0]) + 1.25e-4 * cont[0];
    EXPECT_NEAR(2 * m.expected_heave_rms, 2 * std::sqrt(cont[0]), 2 * (std::sqrt(cont[0] + var_tol) - std::sqrt(cont[0])));
}

// Regression against the note's continuum RMS values (section 3.8, D: 1,500 frequencies over
// 0.15-3.0 rad/s x 31 directions; landing spot 55 m aft of the CG; SS5, PM, U = 5 m/s).
// Tolerance 3 %: the note's 2-digit rounding (0.005 on 0.53 m is 0.9 %), its 0.3 % energy
// truncation, its 31 direction bins versus our 15 (measured below 1 %, see the printout), and the
// stratified sampling of 128 frequencies per bin (bounded in the previous test at < 1 %).
TEST(ShipMotionStatistics, expected_rms_reproduces_the_note_sea_state_5_table) {
    struct Row { double beta, heave, roll_deg, pitch_deg, deck_vel; };
    const Row rows[] = {{180, 0.38, 1.07, 1.02, 0.89}, {150, 0.53, 1.65, 1.02, 0.95}, {90, 0.77, 4.71, 0.85, 0.91}};
    for (const auto& row : rows) {
        ShipMotionModel m;
        m.ship_heading = 0.0;
        m.wave_direction_from = (180.0 - row.beta) * kDeg;  // beta0 = from + 180 - heading
        m.initialize(0.0);
        ASSERT_NEAR(std::abs(m.relative_wave_direction), row.beta * kDeg, 1e-12);
        std::printf("  beta %3.0f: heave %.3f (%.2f) roll %.3f (%.2f) pitch %.3f (%.2f) deck vel %.3f (%.2f)\n", row.beta,
                    m.expected_heave_rms, row.heave, m.expected_roll_rms / kDeg, row.roll_deg,
                    m.expected_pitch_rms / kDeg, row.pitch_deg, m.expected_deck_vertical_velocity_rms, row.deck_vel);
        EXPECT_NEAR(m.expected_heave_rms / row.heave, 1.0, 0.03);
        EXPECT_NEAR(m.expected_roll_rms / kDeg / row.roll_deg, 1.0, 0.03);
        EXPECT_NEAR(m.expected_pitch_rms / kDeg / row.pitch_deg, 1.0, 0.03);
        EXPECT_NEAR(m.expected_deck_vertical_velocity_rms / row.deck_vel, 1.0, 0.03);
    }
}

// Sample RMS over a 36,000 s run sampled every 1 s directly from update_outputs() against the
// expected RMS outputs. The tolerance is not guessed: for these very components the phase-averaged
// standard deviation of the sample variance is computed in closed form
// (relative_sd_of_sample_variance above); the check allows 4 of those standard deviations
// (two-sided false-failure probability ~6e-5 per quantity if near-Gaussian) and also requires
// that allowance to be below 5 % in RMS, so a pass means agreement to better than 5 %.
// Why 36,000 s: the roll response (zeta 0.1) is narrow-band; over 3,600 s the computed 1-sd of the
// sample roll RMS is 3.5 % (heave 2.7 %, pitch 2.9 %), far too loose for a 5 % check, and it falls
// as 1/sqrt(T). Sampling at 1 s is enough: the formula holds for discrete samples exactly, and the
// sample mean square stays unbiased unless 2 omega_e dt is a multiple of 2 pi.
// The deck vertical velocity is the full nonlinear output -spot_velocity_down; it differs from the
// linear expected value by second-order terms (angle x rate x lever: < 55 m x 0.03 rad x 0.03 rad/s
// = 0.05 m/s, an overestimate) which, as products of zero-mean Gaussian-like motions, are
// uncorrelated with the first-order part and raise the RMS by < 1/2 (0.05/0.95)^2 = 0.14 %; 0.2 %
// is added to that tolerance.
TEST(ShipMotionStatistics, long_run_sample_rms_equals_the_expected_rms) {
    ShipMotionModel m = default_model();
    const int k = 36000;
    const double dt = 1.0;
    double sh = 0, sr = 0, sp = 0, sv = 0;
    for (int i = 0; i < k; ++i) {
        m.update_outputs(i * dt, {});
        sh += m.ship_heave * m.ship_heave;
        sr += m.deck_roll * m.deck_roll;
        sp += m.deck_pitch * m.deck_pitch;
        sv += m.spot_velocity_down * m.spot_velocity_down;
    }
    const double rms[4] = {std::sqrt(sh / k), std::sqrt(sr / k), std::sqrt(sp / k), std::sqrt(sv / k)};
    const double expct[4] = {m.expected_heave_rms, m.expected_roll_rms, m.expected_pitch_rms,
                             m.expected_deck_vertical_velocity_rms};
    std::vector<double> ch, cr, cp, cv, w;
    for (const auto& t : m.components()) {
        ch.push_back(std::hypot(t.re[heave], t.im[heave]));
        cr.push_back(std::hypot(t.re[roll], t.im[roll]));
        cp.push_back(std::hypot(t.re[pitch], t.im[pitch]));
        cv.push_back(std::abs(t.encounter_frequency * deck_vertical(t, m.spot_x, m.spot_y)));
        w.push_back(t.encounter_frequency);
    }
    const double sd[4] = {relative_sd_of_sample_variance(ch, w, k, dt), relative_sd_of_sample_variance(cr, w, k, dt),
                          relative_sd_of_sample_variance(cp, w, k, dt), relative_sd_of_sample_variance(cv, w, k, dt)};
    const char* names[4] = {"heave", "roll", "pitch", "deck vertical velocity"};
    for (int d = 0; d < 4; ++d) {
        const double tol_rms = 0.5 * 4.0 * sd[d] + (d == 3 ? 0.002 : 0.0);  // RMS sd = half variance sd
        std::printf("  %-22s sample RMS %.5f expected %.5f (rel. diff %+.2f %%), 1-sd %.2f %%, tolerance %.2f %%\n",
                    names[d], rms[d], expct[d], 100 * (rms[d] / expct[d] - 1), 50 * sd[d], 100 * tol_rms);
        EXPECT_LT(tol_rms, 0.05) << names[d] << ": run too short for a 5 % check";
        EXPECT_NEAR(rms[d] / expct[d], 1.0, tol_rms) << names[d];
    }
}
