// Tests of the definition-fixed random generator (src/math/random.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "math/random.hpp"
#include "model/state_archive.hpp"

using rotorsim::math::splitmix64_next;
using rotorsim::math::Xoshiro256StarStar;

TEST(Random, splitmix64_from_zero_matches_reference_outputs) {
    // Reference: Vigna's splitmix64.c; the same four values are produced by an independent Python
    // transcription and are the widely quoted first outputs from state 0.
    std::uint64_t s = 0;
    EXPECT_EQ(splitmix64_next(s), 0xe220a8397b1dcdafULL);
    EXPECT_EQ(splitmix64_next(s), 0x6e789e6aa1b965f4ULL);
    EXPECT_EQ(splitmix64_next(s), 0x06c45d188009454fULL);
    EXPECT_EQ(splitmix64_next(s), 0xf88bb8a8724c81ecULL);
}

TEST(Random, xoshiro256starstar_from_state_1234_matches_reference_vector) {
    // Reference vector of xoshiro256starstar.c from the state {1, 2, 3, 4} (the Rust rand_xoshiro
    // test vector; reproduced by an independent Python transcription).
    Xoshiro256StarStar g(std::array<std::uint64_t, 4>{1, 2, 3, 4});
    const std::uint64_t expected[] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL,
                                      1216172134540287360ULL, 607988272756665600ULL};
    for (std::uint64_t e : expected) EXPECT_EQ(g.next_u64(), e);
}

TEST(Random, seed_is_expanded_by_splitmix64_and_doubles_take_the_top_53_bits) {
    // Independent Python transcription: seed 1 -> splitmix64 state -> first three xoshiro outputs
    // 0xb3f2af6d0fc710c5, 0x853b559647364cea, 0x92f89756082a4514; (x >> 11) 2^-53 gives the doubles.
    Xoshiro256StarStar g(1);
    Xoshiro256StarStar h(1);
    EXPECT_EQ(g.next_u64(), 0xb3f2af6d0fc710c5ULL);
    EXPECT_EQ(g.next_u64(), 0x853b559647364ceaULL);
    EXPECT_DOUBLE_EQ(h.uniform(), 0.7029218331588505);
    EXPECT_DOUBLE_EQ(h.uniform(), 0.5204366199388569);
    EXPECT_DOUBLE_EQ(h.uniform(), 0.5741057000197225);
}

TEST(Random, uniform_and_normal_have_the_moments_of_their_distributions) {
    // n = 1e6 samples; tolerances are 5 standard errors of the estimators (false-failure rate < 1e-6):
    // uniform mean sd 1/sqrt(12 n) = 2.9e-4; normal mean sd 1/sqrt(n) = 1e-3, variance sd sqrt(2/n).
    const int n = 1000000;
    Xoshiro256StarStar g(42);
    double su = 0.0, umin = 1.0, umax = 0.0;
    for (int i = 0; i < n; ++i) {
        const double u = g.uniform();
        su += u;
        umin = std::min(umin, u);
        umax = std::max(umax, u);
    }
    EXPECT_NEAR(su / n, 0.5, 5.0 / std::sqrt(12.0 * n));
    EXPECT_GE(umin, 0.0);
    EXPECT_LT(umax, 1.0);
    double s1 = 0.0, s2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double z = g.normal();
        s1 += z;
        s2 += z * z;
    }
    const double mean = s1 / n, var = s2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(double(n)));
    EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
}

TEST(Random, archived_state_continues_the_same_sequence) {
    Xoshiro256StarStar g(7);
    for (int i = 0; i < 10; ++i) g.next_u64();
    rotorsim::model::StateArchive save;
    g.archive(save);
    Xoshiro256StarStar h(12345);
    rotorsim::model::StateArchive load(save.bytes().data(), save.bytes().size());
    h.archive(load);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(g.next_u64(), h.next_u64());
}

TEST(Random, different_seeds_give_different_sequences) {
    Xoshiro256StarStar a(1), b(2);
    int equal = 0;
    for (int i = 0; i < 100; ++i) equal += a.next_u64() == b.next_u64();
    EXPECT_EQ(equal, 0);
}
