#pragma once
// A pseudo-random generator whose output is fixed by its definition, so a seeded run gives the same
// numbers with any compiler and standard library (std::uniform_real_distribution and
// std::normal_distribution are not specified bit-for-bit by the C++ standard).
//
//   seeding : the 64-bit seed is expanded by splitmix64 into the four state words
//             (Vigna, https://prng.di.unimi.it/splitmix64.c),
//   engine  : xoshiro256** 1.0 (Blackman & Vigna, https://prng.di.unimi.it/xoshiro256starstar.c),
//   uniform : double in [0, 1) as (x >> 11) * 2^-53 (the 53 high bits),
//   normal  : Box-Muller, one deviate per call from two consecutive uniforms u1, u2:
//             z = sqrt(-2 ln(1 - u1)) * cos(2 pi u2)   (1 - u1 is in (0, 1], so the log is finite).
//             No cached second deviate, so the state is just the four words.
#include <array>
#include <cstdint>

#include "model/state_archive.hpp"

namespace rotorsim::math {

// One step of splitmix64: advances `state` and returns the next output.
std::uint64_t splitmix64_next(std::uint64_t& state);

class Xoshiro256StarStar {
public:
    explicit Xoshiro256StarStar(std::uint64_t seed = 0) { reseed(seed); }
    // State words directly (for reference test vectors); must not be all zero.
    explicit Xoshiro256StarStar(const std::array<std::uint64_t, 4>& state) : s_(state) {}

    void reseed(std::uint64_t seed);
    std::uint64_t next_u64();
    // Uniform double in [0, 1): (next_u64() >> 11) * 2^-53.
    double uniform();
    // Uniform double in [lo, hi): lo + (hi - lo) * uniform().
    double uniform(double lo, double hi);
    // Standard normal deviate (Box-Muller, see above); consumes two uniforms.
    double normal();

    const std::array<std::uint64_t, 4>& state() const { return s_; }
    // Save/restore the generator state (four words).
    void archive(model::StateArchive& ar) { ar.io(s_); }

private:
    std::array<std::uint64_t, 4> s_{};
};

}  // namespace rotorsim::math
