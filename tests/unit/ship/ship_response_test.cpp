// Closed-form RAOs (src/ship/ship_response.hpp) against independent numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "ship/ship_response.hpp"
#include "ship/type22_data.hpp"
#include "test_angles.hpp"

using namespace rotorsim::ship;
namespace {
using rotorsim::test::kDeg;
double phase_deg(std::complex<double> z) { return std::arg(z) / kDeg; }
double angle_diff_deg(double a, double b) { return std::remainder(a - b, 360.0); }

struct RaoRow {
    double omega, beta_deg, omega_e, h3, arg_h3, h5_deg, arg_h5, h4_deg, arg_h4, hdeck, arg_hdeck;
};
constexpr double none = 1e9;  // phase not printed in the table ("—")
}  // namespace

// Regression against the derived RAO table of /work/shared/notes/ship-motion.md section 3.7
// (D: a separate script by the note's author; U = 5 m/s, L 136, B0 14.8, T 5.0, Cb 0.47,
// T_phi 10.3 s, zeta 0.10, r 0.75; deck = vertical motion up at x = -50 m on the centreline).
// Tolerance: half a unit of the last printed digit (0.005 m/m, 0.005 deg/m, 0.005 rad/s, 0.5 deg
// of phase) plus 1e-9. The table was evidently computed with g = 9.81 m/s^2: with it every entry
// agrees within that bound; with 9.80665 the entry most sensitive to g (|H5| at 0.8 rad/s, 135 deg,
// next to the heave-excitation zero) differs by 0.008 deg/m. So this test uses g = 9.81.
TEST(ShipResponse, raos_match_the_derived_type22_table_of_the_note) {
    const RaoRow rows[] = {
        {0.30, 180, 0.35, 0.97, -5, 0.52, 85, 0, none, 1.07, -30},
        {0.50, 180, 0.63, 0.71, -17, 1.33, 73, 0, none, 1.36, -76},
        {0.60, 180, 0.78, 0.38, -31, 1.67, 59, 0, none, 1.51, -107},
        {0.70, 180, 0.95, 0.17, 108, 1.54, 18, 0, none, 1.36, -169},
        {0.80, 180, 1.13, 0.29, 38, 0.04, -52, 0, none, 0.29, 46},
        {1.00, 180, 1.51, 0.02, -175, 0.06, 95, 0, none, 0.05, -106},
        {0.50, 135, 0.59, 0.93, -15, 1.07, 75, 3.80, 18, 1.32, -60},
        {0.70, 135, 0.88, 0.56, -48, 2.14, 42, 1.38, -75, 1.95, -122},
        {0.80, 135, 1.03, 0.00, none, 1.75, -19, 1.05, -80, 1.52, 161},
        {0.40, 90, 0.40, 1.10, -7, 0, none, 1.20, 77, 1.10, -7},
        {0.60, 90, 0.60, 1.27, -16, 0, none, 7.91, 9, 1.27, -16},
        {0.80, 90, 0.80, 1.70, -34, 0, none, 3.66, -70, 1.70, -34},
        {1.00, 90, 1.00, 2.23, -95, 0, none, 2.55, -79, 2.23, -95},
    };
    const ShipResponse ship(type22_batch2, 5.0, 9.81);
    const double tol = 0.005 + 1e-9, tol_phase = 0.5 + 1e-9;
    for (const auto& row : rows) {
        SCOPED_TRACE("omega " + std::to_string(row.omega) + " beta " + std::to_string(row.beta_deg));
        const auto r = ship.at(row.omega, row.beta_deg * kDeg);
        const auto deck = r.h[heave] + (-50.0) * r.h[pitch];
        EXPECT_NEAR(r.encounter_frequency, row.omega_e, tol);
        EXPECT_NEAR(std::abs(r.h[heave]), row.h3, tol);
        EXPECT_NEAR(std::abs(r.h[pitch]) / kDeg, row.h5_deg, tol);
        EXPECT_NEAR(std::abs(r.h[roll]) / kDeg, row.h4_deg, tol);
        EXPECT_NEAR(std::abs(deck), row.hdeck, tol);
        if (row.arg_h3 != none) { EXPECT_NEAR(angle_diff_deg(phase_deg(r.h[heave]), row.arg_h3), 0.0, tol_phase); }
        if (row.arg_h5 != none) { EXPECT_NEAR(angle_diff_deg(phase_deg(r.h[pitch]), row.arg_h5), 0.0, tol_phase); }
        if (row.arg_h4 != none) { EXPECT_NEAR(angle_diff_deg(phase_deg(r.h[roll]), row.arg_h4), 0.0, tol_phase); }
        EXPECT_NEAR(angle_diff_deg(phase_deg(deck), row.arg_hdeck), 0.0, tol_phase);
    }
}

// Long waves (omega = 0.02 rad/s, k = 4.1e-5 1/m, wavelength 154 km): the ship follows the
// surface. Heave -> 1, pitch -> the longitudinal slope -i k cos(beta), roll -> the effective
// transverse slope i r k sin(beta) (note sections 3.4, 3.5). Neglected terms: k T = 2e-4,
// sigma^2/6 < 1e-6, (omega_e/omega_n)^2 = 2.5e-3 (heave/pitch, omega_n = 1.0 rad/s) and 1.1e-3 (roll),
// so a relative tolerance of 5e-3 bounds them.
TEST(ShipResponse, long_wave_limits_follow_the_wave_surface) {
    const ShipResponse ship(type22_batch2, 5.0);
    const double w = 0.02, k = w * w / standard_gravity, r = type22_batch2.roll_effective_slope;
    for (double beta_deg : {0.0, 30.0, 60.0, 135.0, 180.0, -120.0}) {
        SCOPED_TRACE(beta_deg);
        const double b = beta_deg * kDeg;
        const auto h = ship.at(w, b).h;
        EXPECT_NEAR(std::abs(h[heave] - 1.0), 0.0, 5e-3);
        const std::complex<double> slope_x(0.0, -k * std::cos(b)), slope_roll(0.0, r * k * std::sin(b));
        EXPECT_LE(std::abs(h[pitch] - slope_x), 5e-3 * k + 1e-18);
        EXPECT_LE(std::abs(h[roll] - slope_roll), 5e-3 * k + 1e-18);
    }
}

// omega_e = omega - omega^2 U cos(beta) / g (MSS encounter.m). Hand values: head seas, omega 0.5,
// U 5: 0.5 + 0.25 * 5 / 9.80665 = 0.627465; beam seas: omega_e = omega; following seas: zero at
// omega = g / U = 1.961 rad/s (the note's 1.96 at 5 m/s) and negative beyond (waves overtaken).
TEST(ShipResponse, encounter_frequency_is_signed_and_matches_the_doppler_formula) {
    EXPECT_NEAR(encounter_frequency(0.5, 180 * kDeg, 5.0), 0.627465, 1e-6);
    EXPECT_NEAR(encounter_frequency(0.7, 90 * kDeg, 5.0), 0.7, 1e-15);
    EXPECT_NEAR(encounter_frequency(standard_gravity / 5.0, 0.0, 5.0), 0.0, 1e-15);
    EXPECT_LT(encounter_frequency(2.5, 0.0, 5.0), 0.0);
    EXPECT_NEAR(encounter_frequency(2.5, 0.0, 5.0), 2.5 - 6.25 * 5.0 / standard_gravity, 1e-14);
}

// Roll resonance must occur at |omega_e| = omega_phi for both signs of omega_e (a model using
// |omega_e| in the phase or the sign of the damping term wrongly would fail one of them). At
// resonance |H4| = r k |sin beta| / (2 zeta) exactly.
TEST(ShipResponse, roll_resonates_at_negative_encounter_frequency_in_following_seas) {
    const ShipResponse ship(type22_batch2, 5.0);
    const double wphi = 2 * std::numbers::pi / type22_batch2.roll_period, g = standard_gravity, U = 5.0;
    const double b = 45 * kDeg, c = std::cos(b);
    // Solve omega - omega^2 U c / g = -+wphi for the overtaken (negative) and positive branches.
    const double wneg = (1.0 + std::sqrt(1.0 + 4.0 * U * c * wphi / g)) / (2.0 * U * c / g);
    const double wpos = (1.0 - std::sqrt(1.0 - 4.0 * U * c * wphi / g)) / (2.0 * U * c / g);
    for (double w : {wneg, wpos}) {
        const auto r = ship.at(w, b);
        EXPECT_NEAR(std::abs(r.encounter_frequency), wphi, 1e-12);
        const double k = w * w / g;
        const double expected = type22_batch2.roll_effective_slope * k * std::sin(b) /
                                (2.0 * type22_batch2.roll_damping_ratio);
        EXPECT_NEAR(std::abs(r.h[roll]), expected, 1e-12 * expected);
    }
    EXPECT_LT(ship.at(wneg, b).encounter_frequency, 0.0);
}

// In this model heave and pitch share 1/D and have real excitations: their phases differ by
// exactly +-90 deg (note section 3.7); in long head waves pitch leads heave by 90 deg (note 3.4).
TEST(ShipResponse, pitch_is_in_quadrature_with_heave_and_leads_it_in_long_head_waves) {
    const ShipResponse ship(type22_batch2, 5.0);
    for (double w : {0.3, 0.5, 0.7, 0.9}) {
        for (double bd : {120.0, 150.0, 180.0, 30.0}) {
            const auto h = ship.at(w, bd * kDeg).h;
            const double d = std::abs(angle_diff_deg(phase_deg(h[pitch]), phase_deg(h[heave])));
            EXPECT_NEAR(d, 90.0, 1e-9);
        }
    }
    const auto h = ship.at(0.2, 180 * kDeg).h;
    EXPECT_NEAR(angle_diff_deg(phase_deg(h[pitch]), phase_deg(h[heave])), 90.0, 1e-9);
}

// Port/starboard symmetry: beta -> -beta keeps surge, heave, pitch and flips sway, roll, yaw.
TEST(ShipResponse, mirrored_wave_direction_flips_the_lateral_motions_only) {
    const ShipResponse ship(type22_batch2, 7.0);
    for (double bd : {20.0, 70.0, 100.0, 160.0}) {
        const auto a = ship.at(0.6, bd * kDeg).h, b = ship.at(0.6, -bd * kDeg).h;
        for (int n : {surge, heave, pitch}) EXPECT_EQ(a[n], b[n]);
        for (int n : {sway, roll, yaw}) EXPECT_EQ(a[n], -b[n]);
        EXPECT_NE(std::abs(a[roll]), 0.0);
    }
}

// Signs of the lateral estimates against the wave-particle picture (note section 3.6): a wave
// travelling to starboard (beta = +90 deg) in long waves displaces the ship to starboard a quarter
// period after the crest (H2 = -i, the particle displacement), and rolls it port down when the
// surface rises towards starboard: H4 = +i r k (roll is minus the transverse slope).
TEST(ShipResponse, beam_sea_sway_and_roll_signs_follow_the_particle_motion_and_slope) {
    const ShipResponse ship(type22_batch2, 0.0);
    const double w = 0.05, k = w * w / standard_gravity;
    const auto h = ship.at(w, 90 * kDeg).h;
    EXPECT_NEAR(h[sway].real(), 0.0, 1e-12);
    EXPECT_NEAR(h[sway].imag(), -1.0, 1e-3);
    EXPECT_GT(h[roll].imag(), 0.0);
    EXPECT_NEAR(h[roll].imag(), type22_batch2.roll_effective_slope * k, 1e-2 * k);
}

// Roll period of the IMO weather criterion, regression against the note's table (section 3.2,
// D): B 14.8, d 5.0, L 136 m -> 11.9, 11.3, 10.3 s for GM 0.9, 1.0, 1.2 m (printed to 0.1 s:
// tolerance 0.05 s). The note's 9.3 s for GM 1.5 m is not reproduced: by hand C = 0.373 + 0.023
// 14.8/5 - 0.043 1.36 = 0.38260 and 2 C 14.8 / sqrt(1.5) = 9.2468 s, which rounds to 9.2 (the note
// probably rounded 9.25 up); that entry is checked against the hand value instead.
// The default roll period 10.3 s is the GM = 1.2 m entry.
TEST(ShipResponse, imo_roll_period_reproduces_the_type22_estimate) {
    const double gm[] = {0.9, 1.0, 1.2}, tphi[] = {11.9, 11.3, 10.3};
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(imo_roll_period(14.8, 5.0, 136.0, gm[i]), tphi[i], 0.05);
    EXPECT_NEAR(imo_roll_period(14.8, 5.0, 136.0, 1.5), 9.2468, 1e-4);
    EXPECT_NEAR(imo_roll_period(14.8, 5.0, 136.0, 1.2), type22_batch2.roll_period, 0.05);
}
