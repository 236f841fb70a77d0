// The test-signal shapes of --events against their definitions (master/test_signal.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "master/test_signal.hpp"

using namespace rotorsim::master;

namespace {

TestSignal signal(SignalShape shape, double start, double amplitude, double duration) {
    TestSignal s;
    s.shape = shape;
    s.start = start;
    s.amplitude = amplitude;
    s.duration = duration;
    return s;
}

}  // namespace

TEST(TestSignal, StepIsZeroBeforeAndTheChangeFromItsTimeOn) {
    TestSignal s = signal(SignalShape::Step, 2, 0.02, 0);
    EXPECT_EQ(s.value(1.999, 0), 0);
    EXPECT_EQ(s.value(2, 0), 0.02);
    EXPECT_EQ(s.value(100, 0), 0.02);
    EXPECT_EQ(s.jumps(), std::vector<double>{2});
}

TEST(TestSignal, RampRisesLinearlyThenHolds) {
    TestSignal s = signal(SignalShape::Ramp, 2, 0.1, 2);  // 0.1 at a rate of 0.05 per second
    EXPECT_EQ(s.value(1.5, 0), 0);
    EXPECT_EQ(s.value(2, 0), 0);
    EXPECT_DOUBLE_EQ(s.value(2.5, 0), 0.025);
    EXPECT_DOUBLE_EQ(s.value(3, 0), 0.05);
    EXPECT_EQ(s.value(4, 0), 0.1);
    EXPECT_EQ(s.value(9, 0), 0.1);
    TestSignal down = signal(SignalShape::Ramp, 0, -1, 4);
    EXPECT_DOUBLE_EQ(down.value(1, 0), -0.25);
    EXPECT_TRUE(s.jumps().empty());  // continuous
}

TEST(TestSignal, DoubletIsPlusThenMinusAmplitudeForOneWidthEach) {
    TestSignal s = signal(SignalShape::Doublet, 5, 0.02, 0.5);
    const double expected[][2] = {{4.99, 0},     {5, 0.02},      {5.25, 0.02}, {5.49, 0.02}, {5.5, -0.02},
                                  {5.99, -0.02}, {6, 0},         {7, 0}};
    for (const auto& [t, v] : expected) EXPECT_EQ(s.value(t, 0), v) << "t = " << t;
    EXPECT_EQ(s.jumps(), (std::vector<double>{5, 5.5, 6}));
}

TEST(TestSignal, Input3211IsThreeTwoOneOneWidths) {
    const double w = 0.3, a = 0.02, t0 = 5;
    TestSignal s = signal(SignalShape::M3211, t0, a, w);
    // Sampled in the middle of each tenth of a width over 8 widths.
    for (int k = 0; k < 80; ++k) {
        const double tau = (k + 0.5) * w / 10;
        const double units = tau / w;
        double expected = units < 3 ? a : units < 5 ? -a : units < 6 ? a : units < 7 ? -a : 0;
        EXPECT_EQ(s.value(t0 + tau, 0), expected) << "tau = " << tau;
    }
    EXPECT_EQ(s.value(t0 - 1e-3, 0), 0);
    // The pulse areas: 3 - 2 + 1 - 1 = 1 width of +A net.
    EXPECT_EQ(s.jumps(), (std::vector<double>{t0, t0 + 3 * w, t0 + 5 * w, t0 + 6 * w, t0 + 7 * w}));
}

TEST(TestSignal, AJumpWithinTheToleranceCountsAsReached) {
    // A doublet ending at 2 * 0.15 = 0.3, sampled at a time that should be 0.3 but rounded below.
    TestSignal s = signal(SignalShape::Doublet, 0, 1, 0.15);
    const double t = 0.7 - 0.4;  // 0.29999999999999993
    EXPECT_LT(t, 0.3);
    EXPECT_EQ(s.value(t, 0), -1);     // exact comparison: not yet at the end
    EXPECT_EQ(s.value(t, 1e-10), 0);  // with the grid tolerance: the end is reached
}

TEST(TestSignal, LinearSweepPhaseAndFrequency) {
    const double f0 = 0.1, f1 = 2, T = 30;
    for (double tau : {0.0, 1.0, 7.5, 15.0, 29.0, 30.0}) {
        const double phase = 2 * std::numbers::pi * (f0 * tau + (f1 - f0) * tau * tau / (2 * T));
        EXPECT_NEAR(sweep_phase(tau, f0, f1, T, SweepLaw::Linear), phase, 1e-12 * (1 + phase)) << tau;
        // Instantaneous frequency = phase' / 2 pi = f0 + (f1 - f0) tau / T (central difference: exact
        // for a quadratic up to rounding).
        const double d = 1e-3, f = f0 + (f1 - f0) * tau / T;
        const double num = (sweep_phase(tau + d, f0, f1, T, SweepLaw::Linear) -
                            sweep_phase(tau - d, f0, f1, T, SweepLaw::Linear)) / (2 * d) / (2 * std::numbers::pi);
        EXPECT_NEAR(num, f, 1e-9) << tau;
    }
    // Whole sweep: the mean frequency (f0 + f1) / 2 times T cycles.
    EXPECT_NEAR(sweep_phase(T, f0, f1, T, SweepLaw::Linear), 2 * std::numbers::pi * T * (f0 + f1) / 2, 1e-10);
}

TEST(TestSignal, ExponentialSweepPhaseAndFrequency) {
    const double f0 = 0.1, f1 = 2, T = 30, r = f1 / f0;
    for (double tau : {0.0, 1e-6, 1.0, 10.0, 29.0, 30.0}) {
        const double phase = 2 * std::numbers::pi * f0 * T * (std::pow(r, tau / T) - 1) / std::log(r);
        EXPECT_NEAR(sweep_phase(tau, f0, f1, T, SweepLaw::Exponential), phase, 1e-12 * (1 + phase)) << tau;
        if (tau < 1) continue;
        const double d = 1e-4, f = f0 * std::pow(r, tau / T);
        const double num = (sweep_phase(tau + d, f0, f1, T, SweepLaw::Exponential) -
                            sweep_phase(tau - d, f0, f1, T, SweepLaw::Exponential)) / (2 * d) / (2 * std::numbers::pi);
        EXPECT_NEAR(num, f, 1e-7 * f) << tau;
    }
    // Equal time per octave: the frequency doubles every T ln 2 / ln r seconds.
    const double octave = T * std::log(2.0) / std::log(r);
    auto freq = [&](double tau) {
        const double d = 1e-4;
        return (sweep_phase(tau + d, f0, f1, T, SweepLaw::Exponential) -
                sweep_phase(tau - d, f0, f1, T, SweepLaw::Exponential)) / (2 * d) / (2 * std::numbers::pi);
    };
    EXPECT_NEAR(freq(5 + octave) / freq(5), 2, 1e-6);
    // Equal end frequencies: a plain sine for either law.
    EXPECT_NEAR(sweep_phase(3, 0.5, 0.5, 10, SweepLaw::Exponential), 2 * std::numbers::pi * 1.5, 1e-12);
}

TEST(TestSignal, SweepIsTheAmplitudeTimesTheSineOfItsPhaseOverItsDuration) {
    TestSignal s = signal(SignalShape::Sweep, 10, 0.01, 30);
    s.f0 = 0.1;
    s.f1 = 2;
    s.law = SweepLaw::Linear;
    EXPECT_EQ(s.value(9.9, 0), 0);
    EXPECT_EQ(s.value(10, 0), 0);  // sin 0: the sweep starts continuously
    for (double t : {10.3, 17.0, 25.5, 39.99, 40.0})
        EXPECT_DOUBLE_EQ(s.value(t, 0), 0.01 * std::sin(sweep_phase(t - 10, 0.1, 2, 30, SweepLaw::Linear))) << t;
    EXPECT_EQ(s.value(40.01, 0), 0);
    EXPECT_TRUE(s.jumps().empty());
}
