#include "sensors/actuator_channel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "math/linear_algebra.hpp"
#include "model/model.hpp"

namespace rotorsim::sensors {

namespace {

void require(bool ok, const char* prefix, const char* name, double value, const char* rule) {
    if (!ok)
        throw model::ModelError(std::string("parameter ") + prefix + name + " = " + std::to_string(value) +
                                " " + rule);
}

double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

}  // namespace

void ActuatorChannel::initialize(const ActuatorParameters& p, const char* prefix) {
    require(p.order == 1 || p.order == 2, prefix, "order", p.order, "must be 1 or 2");
    require(p.bandwidth > 0, prefix, "bandwidth", p.bandwidth, "must be > 0");
    require(p.natural_frequency > 0, prefix, "natural_frequency", p.natural_frequency, "must be > 0");
    require(p.damping_ratio > 0, prefix, "damping_ratio", p.damping_ratio, "must be > 0");
    if (p.position_limits_on) {
        require(p.position_max > p.position_min, prefix, "position_max", p.position_max,
                "must be greater than position_min");
        require(p.initial_position >= p.position_min && p.initial_position <= p.position_max, prefix,
                "initial_position", p.initial_position, "must lie within [position_min, position_max]");
    }
    if (p.rate_limit_on) require(p.rate_limit > 0, prefix, "rate_limit", p.rate_limit, "must be > 0");
    require(p.deadband >= 0, prefix, "deadband", p.deadband, "must be >= 0");
    require(p.hysteresis >= 0, prefix, "hysteresis", p.hysteresis, "must be >= 0");
    require(p.delay >= 0, prefix, "delay", p.delay, "must be >= 0");
    p_ = p;
    y_ = p.initial_position;
    v_ = 0.0;
    rate_ = 0.0;
    backlash_ = p.initial_position;
    // Before the start the actuator has been commanded to its initial position for ever.
    history_.assign(1, Sample{-std::numeric_limits<double>::max(), p.initial_position});
}

double ActuatorChannel::limit_position(double y) const {
    return p_.position_limits_on ? std::clamp(y, p_.position_min, p_.position_max) : y;
}

void ActuatorChannel::step(double t0, double t1, double command) {
    // Backlash: the servo side moves only once the command has taken up the play.
    const double half = 0.5 * p_.hysteresis;
    if (command > backlash_ + half) backlash_ = command - half;
    if (command < backlash_ - half) backlash_ = command + half;
    history_.push_back(Sample{t0, limit_position(backlash_)});

    // Walk the delayed command u(t - delay) over [t0, t1] piece by piece.
    double t = t0;
    for (std::size_t i = 0; i < history_.size() && t < t1; ++i) {
        const double piece_end = i + 1 < history_.size() ? history_[i + 1].time + p_.delay : t1;
        const double b = std::min(piece_end, t1);
        if (b > t) {
            advance(history_[i].value, b - t);
            t = b;
        }
    }
    // Drop what can no longer act: keep the last sample already in force at t1 and all later ones.
    std::size_t keep = 0;
    while (keep + 1 < history_.size() && history_[keep + 1].time + p_.delay <= t1) ++keep;
    history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(keep));
    const double in_force = history_.front().value;
    rate_ = p_.order == 1 ? first_order_rate(in_force) : v_;
}

void ActuatorChannel::advance(double command, double h) {
    if (p_.order == 1)
        advance_first_order(command, h);
    else
        advance_second_order(command, h);
}

double ActuatorChannel::first_order_rate(double command) const {
    const double e = command - y_;
    if (std::abs(e) <= p_.deadband) return 0.0;
    double r = p_.bandwidth * (e - p_.deadband * sign(e));
    if (p_.rate_limit_on) r = std::clamp(r, -p_.rate_limit, p_.rate_limit);
    return r;
}

// Exact solution of y' = sat_R(w * dz_d(c - y)) with c constant over h: the dead band moves the
// target to c -+ d, the rate limit turns the start into a straight slew at R until the error is
// R/w, then the lag is exponential. The command is already inside the position limits, and y moves
// monotonically towards it, so the position limit is never crossed.
void ActuatorChannel::advance_first_order(double command, double h) {
    const double e0 = command - y_;
    if (std::abs(e0) <= p_.deadband) return;
    const double s = sign(e0);
    const double target = command - p_.deadband * s;
    const double w = p_.bandwidth;
    double e = target - y_;
    if (p_.rate_limit_on && w * std::abs(e) > p_.rate_limit) {
        const double slew_time = (std::abs(e) - p_.rate_limit / w) / p_.rate_limit;
        if (h <= slew_time) {
            y_ += s * p_.rate_limit * h;
            return;
        }
        y_ += s * p_.rate_limit * slew_time;
        h -= slew_time;
        e = s * p_.rate_limit / w;
    }
    y_ = limit_position(target - e * std::exp(-w * h));
}

// x'' = wn^2 dz_d(c - x) - 2 zeta wn x', |x'| <= R, x within the end stops.
void ActuatorChannel::advance_second_order(double command, double h) {
    const double wn = p_.natural_frequency, z = p_.damping_ratio;
    const bool nonlinear = p_.rate_limit_on || p_.position_limits_on || p_.deadband > 0;
    const int n = nonlinear ? std::max(1, static_cast<int>(std::ceil(h / kSecondOrderSubstep))) : 1;
    const double dt = h / n;
    Eigen::Matrix2d a;
    a << 0.0, 1.0, -wn * wn, -2.0 * z * wn;
    const Eigen::Matrix2d phi = math::matrix_exponential(a * dt);
    const double decay = std::exp(-2.0 * z * wn * dt);
    for (int k = 0; k < n; ++k) {
        const double e = command - y_;
        if (std::abs(e) <= p_.deadband) {
            // Inside the dead band only the damping acts (exact for this sub-step).
            y_ += v_ * (1.0 - decay) / (2.0 * z * wn);
            v_ *= decay;
        } else {
            const double target = command - p_.deadband * sign(e);
            const Eigen::Vector2d x = phi * Eigen::Vector2d(y_ - target, v_);
            y_ = target + x(0);
            v_ = x(1);
        }
        if (p_.rate_limit_on) v_ = std::clamp(v_, -p_.rate_limit, p_.rate_limit);
        if (p_.position_limits_on) {
            // End stop: the position stops there and the motion into the stop is lost.
            if (y_ >= p_.position_max) {
                y_ = p_.position_max;
                v_ = std::min(v_, 0.0);
            } else if (y_ <= p_.position_min) {
                y_ = p_.position_min;
                v_ = std::max(v_, 0.0);
            }
        }
    }
}

void ActuatorChannel::archive(model::StateArchive& ar) {
    ar.io(p_);
    ar.io(y_);
    ar.io(v_);
    ar.io(rate_);
    ar.io(backlash_);
    ar.io(history_);
}

}  // namespace rotorsim::sensors
