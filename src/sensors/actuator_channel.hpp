#pragma once
// One servo actuator channel: command -> hysteresis (backlash) -> position-limit on the command ->
// transport delay -> dynamics (first-order lag or second-order) with servo dead band on the position
// error, rate limit and position limit -> actual position.
//
// The command is held constant over each communication step (co-simulation zero-order hold), so the
// delayed command is piecewise constant with breaks at (command time + delay). Over each constant
// piece the first-order channel is advanced by its exact analytic solution (also with the rate limit
// and the dead band, which only shift the target or make the motion a straight slew), so the output
// is the exact continuous response for any communication step and any delay. The second-order
// channel is exact without limits and dead band; with them it is advanced in sub-steps of at most
// kSecondOrderSubstep, with the limits applied at each sub-step (documented approximation).
#include <vector>

#include "model/state_archive.hpp"

namespace rotorsim::sensors {

struct ActuatorParameters {
    // Defaults: HIL paper (Sudiyanto, Budiyono, Sutarto 2005, eq. 72): G(s) = 15/(s+15), no
    // limits, no dead band, no delay (the paper has none). Second-order values: estimate, a
    // typical small electro-mechanical servo (wn = 30 rad/s, zeta = 0.7); off by default.
    int order = 1;                    // 1: first-order lag, 2: second-order
    double bandwidth = 15.0;          // rad/s, first-order pole (1/time constant)
    double natural_frequency = 30.0;  // rad/s, second-order
    double damping_ratio = 0.7;       // -, second-order
    bool position_limits_on = false;
    double position_min = -0.5;       // rad (estimate: +-28.6 deg servo travel)
    double position_max = 0.5;        // rad
    bool rate_limit_on = false;
    double rate_limit = 5.0;          // rad/s (estimate: 0.1 s per 30 deg hobby servo ~ 5.2 rad/s)
    double deadband = 0.0;            // rad, servo ignores position errors smaller than this
    double hysteresis = 0.0;          // rad, width of the backlash (play) between command and servo
    double delay = 0.0;               // s, transport delay
    double initial_position = 0.0;    // rad, position (and held command) before the start
};

class ActuatorChannel {
public:
    static constexpr double kSecondOrderSubstep = 1e-3;  // s

    // Validate (throws model::ModelError naming `prefix` + parameter) and reset to the start.
    void initialize(const ActuatorParameters& p, const char* prefix);
    // Advance over [t0, t1] with `command` held over the step (the value at t0).
    void step(double t0, double t1, double command);

    double position() const { return y_; }
    double rate() const { return rate_; }
    // The command after hysteresis and command limit, before the delay (for tests and outputs).
    double effective_command() const { return backlash_; }

    void archive(model::StateArchive& ar);

private:
    struct Sample {
        double time;   // command time (before the delay)
        double value;  // command after hysteresis and limit
    };
    void advance(double target, double h);
    void advance_first_order(double command, double h);
    void advance_second_order(double command, double h);
    double limit_position(double y) const;
    double first_order_rate(double command) const;

    ActuatorParameters p_;
    double y_ = 0.0, v_ = 0.0, rate_ = 0.0;
    double backlash_ = 0.0;
    std::vector<Sample> history_;  // time-ordered; the first entry holds before everything after it
};

}  // namespace rotorsim::sensors
