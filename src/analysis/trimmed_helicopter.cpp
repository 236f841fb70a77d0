#include "analysis/trimmed_helicopter.hpp"

#include <numbers>

#include "model/model.hpp"

namespace rotorsim::analysis {

void TrimmedHelicopterModel::initialize(double start_time) {
    HelicopterModel::initialize(start_time);
    trimmed_ = false;
    if (!start_trimmed) return;
    FlightCondition fc;
    fc.speed = trim_speed;
    fc.gamma = trim_flight_path_angle;
    fc.chi = trim_track_angle;
    fc.turn_rate = trim_turn_rate;
    fc.altitude = initial_altitude;
    fc.heading = initial_heading;
    TrimOptions options;
    options.throw_on_failure = false;
    averaging_ = trim_revolution_average;
    try {
        trim_ = trim(*this, fc, options);
    } catch (...) {
        averaging_ = false;
        throw;
    }
    averaging_ = false;
    if (!trim_.converged) throw model::ModelError("trim at the start condition failed: " + trim_.message);
    apply_trim(*this, trim_);
    trimmed_ = true;
    trim_collective = trim_.collective;
    trim_longitudinal_cyclic = trim_.longitudinal_cyclic;
    trim_lateral_cyclic = trim_.lateral_cyclic;
    trim_tail_collective = trim_.tail_collective;
    trim_roll = trim_.roll;
    trim_pitch = trim_.pitch;
    trim_residual = trim_.max_weighted_residual;
    trim_iterations = trim_.iterations;
}

void TrimmedHelicopterModel::initial_state(std::span<double> x) const {
    if (!trimmed_) {
        HelicopterModel::initial_state(x);
        return;
    }
    std::copy(trim_.state.begin(), trim_.state.end(), x.begin());
    // The trim is position-free: place it where the parameters say.
    x[vehicle::RigidBody::kX] = initial_north;
    x[vehicle::RigidBody::kY] = initial_east;
    x[vehicle::RigidBody::kZ] = -initial_altitude;
}

void TrimmedHelicopterModel::derivatives(double t, std::span<const double> x, std::span<double> xdot) const {
    if (!averaging_) {
        HelicopterModel::derivatives(t, x, xdot);
        return;
    }
    // Mean over one blade passage 2 pi / N_b of the first-blade azimuth, all else held.
    const double passage = 2.0 * std::numbers::pi / configuration().main_rotor.blade_count;
    std::vector<double> xs(x.begin(), x.end()), d(x.size());
    std::fill(xdot.begin(), xdot.end(), 0.0);
    for (int k = 0; k < kAverageSamples; ++k) {
        xs[kRotorOffset] = x[kRotorOffset] + passage * k / kAverageSamples;
        HelicopterModel::derivatives(t, xs, d);
        for (std::size_t i = 0; i < d.size(); ++i) xdot[i] += d[i] / kAverageSamples;
    }
}

}  // namespace rotorsim::analysis
