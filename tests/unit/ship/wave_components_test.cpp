// Seeded wave components (src/ship/wave_components.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ship/wave_components.hpp"

using namespace rotorsim::ship;

// Sum 1/2 A^2 = m0 = Hs^2/16 for the discretisation itself (equal-energy strata, exact weights):
// only rounding remains (1e-13 relative for ~2000 terms), for any seed, shape and count.
// The implied significant wave height 4 sqrt(sum 1/2 A^2) is therefore Hs.
TEST(WaveComponents, component_variance_equals_hs_squared_over_16_exactly) {
    for (auto shape : {SpectrumShape::pierson_moskowitz, SpectrumShape::jonswap}) {
        for (bool lc : {false, true}) {
            for (std::uint64_t seed : {1ULL, 99ULL}) {
                const WaveSpectrum s(shape, 3.25, 9.7);
                const auto c = generate_wave_components(s, {128, 15, lc}, seed);
                EXPECT_EQ(c.size(), lc ? 128u : 128u * 15u);
                double var = 0.0;
                for (const auto& x : c) var += 0.5 * x.amplitude * x.amplitude;
                EXPECT_NEAR(var / (3.25 * 3.25 / 16.0), 1.0, 1e-13);
                EXPECT_NEAR(4.0 * std::sqrt(var), 3.25, 1e-12);
            }
        }
    }
}

// Each component lies in its own equal-energy stratum, so the set follows the spectrum:
// its first moment sum 1/2 A^2 omega matches the continuous m1 (mean period T1 = 0.772 Tp for PM,
// note 1.3). Stratified sampling error of m1 with 128 strata is ~ (stratum width)/sqrt(12*128)
// relative to m1, below 0.1 %; the 10 wp limit moves 0.0125 % of the energy. Tolerance 0.3 %.
TEST(WaveComponents, frequencies_are_stratified_by_equal_energy) {
    const WaveSpectrum s(SpectrumShape::pierson_moskowitz, 3.25, 9.7);
    const int n = 128;
    const auto c = generate_wave_components(s, {n, 1, true}, 7);
    double m0 = 0.0, m1 = 0.0;
    for (int j = 0; j < n; ++j) {
        const double lo = s.frequency_at_energy_fraction(double(j) / n);
        const double hi = s.frequency_at_energy_fraction(double(j + 1) / n);
        EXPECT_GE(c[j].frequency, lo);
        EXPECT_LE(c[j].frequency, hi);
        m0 += 0.5 * c[j].amplitude * c[j].amplitude;
        m1 += 0.5 * c[j].amplitude * c[j].amplitude * c[j].frequency;
    }
    const double t1 = 2 * std::numbers::pi * m0 / m1;
    EXPECT_NEAR(t1 / 9.7, 0.772, 0.003 * 0.772);
    for (const auto& x : c) {
        EXPECT_GE(x.phase, 0.0);
        EXPECT_LT(x.phase, 2 * std::numbers::pi);
    }
}

// cos^2 spreading: bin weights are the exact integrals of (2/pi) cos^2; they sum to 1, are
// symmetric, and the directional variance sum w mu^2 approaches the continuous
// pi^2/12 - 1/2 = 0.32247 rad^2 (D: integral of mu^2 (2/pi) cos^2 mu) to the midpoint-rule error
// (~(pi/M)^2/12 = 3.7e-3 rad^2 for M = 15).
TEST(WaveComponents, directions_follow_cos2_spreading) {
    EXPECT_NEAR(cos2_spreading_weight(-std::numbers::pi / 2, std::numbers::pi / 2), 1.0, 1e-15);
    const WaveSpectrum s(SpectrumShape::pierson_moskowitz, 1.0, 8.0);
    const auto c = generate_wave_components(s, {4, 15, false}, 3);
    double wsum = 0.0, mu2 = 0.0;
    for (const auto& x : c) {
        const double w = 0.5 * x.amplitude * x.amplitude / s.zeroth_moment();
        wsum += w;
        mu2 += w * x.direction * x.direction;
    }
    EXPECT_NEAR(wsum, 1.0, 1e-14);
    EXPECT_NEAR(mu2, std::numbers::pi * std::numbers::pi / 12.0 - 0.5, 4e-3);
    for (int m = 0; m < 15; ++m) EXPECT_NEAR(c[4 * m].direction, -c[4 * (14 - m)].direction, 1e-15);
}

TEST(WaveComponents, same_seed_repeats_and_different_seed_differs) {
    const WaveSpectrum s(SpectrumShape::jonswap, 2.0, 8.0);
    const auto a = generate_wave_components(s, {64, 5, false}, 11);
    const auto b = generate_wave_components(s, {64, 5, false}, 11);
    const auto c = generate_wave_components(s, {64, 5, false}, 12);
    ASSERT_EQ(a.size(), b.size());
    int same_phase = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].frequency, b[i].frequency);
        EXPECT_EQ(a[i].phase, b[i].phase);
        same_phase += a[i].phase == c[i].phase;
    }
    EXPECT_EQ(same_phase, 0);
}

TEST(WaveComponents, calm_sea_has_no_components) {
    const WaveSpectrum s(SpectrumShape::pierson_moskowitz, 0.0, 9.7);
    EXPECT_TRUE(generate_wave_components(s, {128, 15, false}, 1).empty());
}
