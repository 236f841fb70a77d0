#pragma once
// A seeded, finite set of regular wave components representing a (short-crested) sea
// (note sections 2.2 and 2.4).
//
// Choice made here (documented in the FMU documentation):
//  * Directions: the cos^2 spreading D(mu) = (2/pi) cos^2(mu), |mu| <= 90 deg, relative to the mean
//    wave direction (P: MSS waveDirectionalSpectrum.m) is split into M equal bins; each bin carries
//    its exact weight w_m = integral of D over the bin = [mu + sin mu cos mu]/pi between the edges
//    (D), and its components travel in the bin-centre direction. Long-crested: M = 1, mu = 0, w = 1.
//  * Frequencies: "equal energy" with stratified random placement. For each direction bin the
//    spectrum is cut into N strata of equal energy m0/N; component j of bin m is placed at
//    omega = F^-1((j + v) / N), v ~ U[0, 1), F the cumulative energy fraction of WaveSpectrum.
//    Every frequency is different (no repeat period, no two components sharing an encounter
//    frequency in head seas), components crowd near the peak where the ship responds, and
//  * amplitudes are fixed: A_jm = sqrt(2 m0 w_m / N), so sum 1/2 A^2 = m0 = Hs^2/16 exactly for any
//    seed (only rounding). Fixed amplitudes with random phases distort wave-group statistics
//    (Tucker, Challenor & Carter 1984): a documented limitation.
//  * Phases: epsilon ~ U[0, 2 pi).
//  * Random numbers: Xoshiro256StarStar seeded with `seed`; draws in the order
//    for m = 0..M-1, for j = 0..N-1: v, then epsilon / (2 pi).
//  * Hs = 0 gives no components at all (a flat sea, exactly).
#include <cstdint>
#include <vector>

#include "ship/wave_spectrum.hpp"

namespace rotorsim::ship {

struct WaveComponent {
    double amplitude;  // m
    double frequency;  // rad/s, absolute (earth-fixed) circular frequency omega
    double direction;  // rad, mu: travel direction relative to the mean wave direction
    double phase;      // rad, epsilon in [0, 2 pi)
};

struct WaveDiscretisation {
    int frequency_count = 128;  // N strata per direction (E: note section 7 uses 128 frequencies)
    int direction_count = 15;   // M direction bins over +-90 deg (E: note section 7)
    bool long_crested = false;  // true: one direction (mu = 0)
};

// Weight of the cos^2 spreading function between directions a and b (|a|, |b| <= pi/2).
double cos2_spreading_weight(double a, double b);

// Components in the order m-major (all frequencies of direction bin 0 first).
std::vector<WaveComponent> generate_wave_components(const WaveSpectrum& spectrum,
                                                    const WaveDiscretisation& discretisation,
                                                    std::uint64_t seed);

}  // namespace rotorsim::ship
