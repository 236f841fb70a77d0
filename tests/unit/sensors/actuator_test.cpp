// ActuatorChannel / ActuatorsModel against analytic responses.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/model.hpp"
#include "sensors/actuators_model.hpp"

using rotorsim::sensors::ActuatorChannel;
using rotorsim::sensors::ActuatorParameters;

namespace {

// Step `steps` communication steps of size h with a constant command; returns positions after each.
std::vector<double> run(ActuatorChannel& ch, double h, int steps, double command, double t0 = 0.0) {
    std::vector<double> y;
    for (int k = 0; k < steps; ++k) {
        ch.step(t0 + k * h, t0 + (k + 1) * h, command);
        y.push_back(ch.position());
    }
    return y;
}

}  // namespace

TEST(Actuator, step_response_time_constant_is_one_fifteenth_second) {
    // HIL paper eq. 72: 15/(s+15), tau = 1/15 s. Measure tau as the 63.2 % crossing time,
    // interpolated linearly between 1 ms samples (interpolation error < 1e-5 s, far below 1 %).
    ActuatorChannel ch;
    ch.initialize(ActuatorParameters{}, "");
    const double h = 1e-3;
    const auto y = run(ch, h, 300, 1.0);
    const double level = 1.0 - std::exp(-1.0);
    double tau = -1;
    double prev = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) {
        if (y[k] >= level) {
            tau = (k + (level - prev) / (y[k] - prev)) * h;
            break;
        }
        prev = y[k];
    }
    EXPECT_NEAR(tau, 1.0 / 15.0, 0.01 / 15.0);
    std::printf("measured time constant %.7f s (1/15 = %.7f), error %.2e relative\n", tau, 1.0 / 15,
                std::abs(tau * 15 - 1));
}

TEST(Actuator, without_limits_matches_the_analytic_first_order_response_for_any_command_sequence) {
    // Piecewise-constant commands with variable communication steps: the exact solution is
    // y(t1) = c + (y(t0) - c) exp(-15 h) per step. Tolerance 1e-6 (the issue's); expected ~1e-15.
    ActuatorChannel ch;
    ch.initialize(ActuatorParameters{}, "");
    double t = 0, y = 0, worst = 0;
    for (int k = 0; k < 2000; ++k) {
        const double h = 0.001 + 0.004 * ((k * 7919) % 13) / 13.0;
        const double c = std::sin(0.01 * k) + 0.3 * ((k / 50) % 2);
        ch.step(t, t + h, c);
        y = c + (y - c) * std::exp(-15.0 * h);
        t += h;
        worst = std::max(worst, std::abs(ch.position() - y));
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(worst, 1e-12) << "the update is the exact solution; only rounding should remain";
}

TEST(Actuator, transport_delay_shifts_the_response_exactly_even_when_not_a_multiple_of_the_step) {
    // Delay 0.0123 s with 5 ms steps: y(t) = 1 - exp(-15 (t - 0.0123)) for t > 0.0123, else 0.
    ActuatorParameters p;
    p.delay = 0.0123;
    ActuatorChannel ch;
    ch.initialize(p, "");
    const double h = 0.005;
    const auto y = run(ch, h, 100, 1.0);
    for (std::size_t k = 0; k < y.size(); ++k) {
        const double t = (k + 1) * h;
        const double expected = t > p.delay ? 1.0 - std::exp(-15.0 * (t - p.delay)) : 0.0;
        EXPECT_NEAR(y[k], expected, 1e-12) << "t = " << t;
    }
}

TEST(Actuator, rate_limit_is_honoured_exactly_and_reached) {
    // A 1 rad step with R = 2 rad/s: w * e = 15 rad/s > R, so the servo slews at exactly R until
    // the error is R/w, then follows the exponential. Slew ends at t_s = (1 - 2/15)/2 s.
    ActuatorParameters p;
    p.rate_limit_on = true;
    p.rate_limit = 2.0;
    ActuatorChannel ch;
    ch.initialize(p, "");
    const double h = 0.004;
    const auto y = run(ch, h, 400, 1.0);
    double prev = 0, max_rate = 0;
    for (double v : y) {
        max_rate = std::max(max_rate, (v - prev) / h);
        prev = v;
    }
    EXPECT_LE(max_rate, 2.0 * (1 + 1e-12));
    EXPECT_NEAR(max_rate, 2.0, 1e-9) << "the limit is reached during the slew";
    const double ts = (1.0 - 2.0 / 15.0) / 2.0;
    // Analytic value at t = 0.6 s (after the slew): 1 - (2/15) exp(-15 (0.6 - ts)).
    EXPECT_NEAR(y[149], 1.0 - (2.0 / 15.0) * std::exp(-15.0 * (0.6 - ts)), 1e-12);
    EXPECT_NEAR(y[49], 2.0 * 0.2, 1e-12) << "pure slew at t = 0.2 s";
}

TEST(Actuator, position_limits_are_honoured_exactly_first_and_second_order) {
    for (int order : {1, 2}) {
        ActuatorParameters p;
        p.order = order;
        p.position_limits_on = true;
        p.position_min = -0.2;
        p.position_max = 0.3;
        ActuatorChannel ch;
        ch.initialize(p, "");
        double hi = -1, lo = 1;
        for (int k = 0; k < 2000; ++k) {
            ch.step(k * 0.002, (k + 1) * 0.002, (k / 250) % 2 ? -1.0 : 1.0);
            hi = std::max(hi, ch.position());
            lo = std::min(lo, ch.position());
        }
        // Never beyond a stop. The second-order servo overshoots into the stop and sits on it; the
        // first-order one approaches the clamped command exponentially (within 0.5 s, e^-7.5 of
        // the 1.2 rad excursion < 1e-3).
        EXPECT_LE(hi, 0.3) << "order " << order;
        EXPECT_GE(lo, -0.2) << "order " << order;
        if (order == 2) {
            EXPECT_EQ(hi, 0.3);
            EXPECT_EQ(lo, -0.2);
        } else {
            EXPECT_GT(hi, 0.3 - 1e-3);
            EXPECT_LT(lo, -0.2 + 1e-3);
        }
    }
}

TEST(Actuator, second_order_matches_the_analytic_underdamped_step_response) {
    // y = 1 - exp(-z wn t) (cos wd t + z wn / wd sin wd t), wd = wn sqrt(1 - z^2).
    ActuatorParameters p;
    p.order = 2;
    ActuatorChannel ch;
    ch.initialize(p, "");
    const double wn = p.natural_frequency, z = p.damping_ratio, wd = wn * std::sqrt(1 - z * z);
    const auto y = run(ch, 0.003, 300, 1.0);
    for (std::size_t k = 0; k < y.size(); ++k) {
        const double t = (k + 1) * 0.003;
        const double e = 1 - std::exp(-z * wn * t) * (std::cos(wd * t) + z * wn / wd * std::sin(wd * t));
        EXPECT_NEAR(y[k], e, 1e-9) << t;
    }
}

TEST(Actuator, dead_band_stops_short_and_ignores_small_commands) {
    // First order with dead band d: target c - d, y = (c - d)(1 - exp(-15 t)); a command within d
    // of the position does not move it at all.
    ActuatorParameters p;
    p.deadband = 0.05;
    ActuatorChannel ch;
    ch.initialize(p, "");
    run(ch, 0.01, 10, 0.04);
    EXPECT_EQ(ch.position(), 0.0);
    const auto y = run(ch, 0.01, 100, 1.0, 0.1);
    EXPECT_NEAR(y.back(), 0.95 * (1 - std::exp(-15.0 * 1.0)), 1e-12);
}

TEST(Actuator, hysteresis_is_a_backlash_of_the_given_width) {
    // Backlash width 0.1: going up the servo side lags the command by 0.05, going down it leads it.
    ActuatorParameters p;
    p.hysteresis = 0.1;
    ActuatorChannel ch;
    ch.initialize(p, "");
    run(ch, 0.01, 300, 1.0);
    EXPECT_NEAR(ch.position(), 0.95, 1e-12);
    run(ch, 0.01, 300, 0.96, 3.0);  // reversal smaller than the play: no motion
    EXPECT_NEAR(ch.position(), 0.95, 1e-12);
    run(ch, 0.01, 300, 0.5, 6.0);
    EXPECT_NEAR(ch.position(), 0.55, 1e-12);
}

TEST(Actuator, non_physical_parameters_are_refused_naming_the_parameter) {
    rotorsim::sensors::ActuatorsModel m;
    m.parameters[2].bandwidth = 0;
    try {
        m.initialize(0);
        FAIL() << "zero bandwidth accepted";
    } catch (const rotorsim::model::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("ch3_bandwidth"), std::string::npos) << e.what();
    }
    m.parameters[2].bandwidth = 15;
    m.parameters[0].delay = -0.1;
    EXPECT_THROW(m.initialize(0), rotorsim::model::ModelError);
    m.parameters[0].delay = 0;
    m.parameters[1].rate_limit_on = true;
    m.parameters[1].rate_limit = 0;
    EXPECT_THROW(m.initialize(0), rotorsim::model::ModelError);
    m.parameters[1].rate_limit_on = false;
    m.parameters[3].order = 3;
    EXPECT_THROW(m.initialize(0), rotorsim::model::ModelError);
    m.parameters[3].order = 1;
    EXPECT_NO_THROW(m.initialize(0));
}

TEST(Actuator, archive_restores_the_delay_line_bit_for_bit) {
    rotorsim::sensors::ActuatorsModel a;
    for (auto& p : a.parameters) p.delay = 0.05;
    a.initialize(0);
    double t = 0;
    for (int k = 0; k < 10; ++k, t += 0.01) {
        a.command = {0.1 * k, -0.1, 0.2, 0.3};
        a.end_of_step(t, t + 0.01, {});
    }
    rotorsim::model::StateArchive save;
    a.archive(save);
    rotorsim::sensors::ActuatorsModel b;  // never initialized: everything comes from the archive
    b.parameters = a.parameters;
    rotorsim::model::StateArchive load(save.bytes().data(), save.bytes().size());
    b.archive(load);
    for (int k = 0; k < 10; ++k, t += 0.01) {
        a.command = b.command = {0.5, 0.1 * k, -0.2, 0.0};
        a.end_of_step(t, t + 0.01, {});
        b.end_of_step(t, t + 0.01, {});
        a.update_outputs(t, {});
        b.update_outputs(t, {});
        EXPECT_EQ(a.position, b.position);
    }
}
