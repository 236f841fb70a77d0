#include "sensors/gps_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sensors/wgs84.hpp"

namespace rotorsim::sensors {

namespace {

void require(bool ok, const char* name, double value, const char* rule) {
    if (!ok) throw model::ModelError(std::string("parameter ") + name + " = " + std::to_string(value) + " " + rule);
}

// CEP50 -> per-axis sigma for a circular 2-D Gaussian (radius containing half the fixes).
const double kCepPerSigma = std::sqrt(2.0 * std::numbers::ln2);

}  // namespace

bool GpsModel::at(double a, double b) const { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

void GpsModel::initialize(double start_time) {
    require(sample_period > 0, "sample_period", sample_period, "must be > 0");
    require(latency >= 0, "latency", latency, "must be >= 0");
    require(position_cep50 >= 0, "position_cep50", position_cep50, "must be >= 0");
    require(velocity_cep50 >= 0, "velocity_cep50", velocity_cep50, "must be >= 0");
    require(position_correlation_time > 0, "position_correlation_time", position_correlation_time, "must be > 0");
    require(velocity_correlation_time > 0, "velocity_correlation_time", velocity_correlation_time, "must be > 0");
    require(std::abs(reference_latitude) <= std::numbers::pi / 2, "reference_latitude", reference_latitude,
            "must lie within [-pi/2, pi/2]");
    start_time_ = start_time;
    derive();
    rng_.reseed(static_cast<std::uint64_t>(static_cast<std::uint32_t>(seed)));
    // The paper's random initial condition: a stationary draw, so statistics hold from the start.
    for (int i = 0; i < 6; ++i) error_[i] = errors_on ? process_[i].initial(rng_) : 0.0;
    next_sample_ = 0;
    pending_.clear();
    position = velocity = {};
    fix_time = 0.0;
    fix_count = 0;
    new_fix = fix_valid = false;
    const auto g = wgs84::from_ned({reference_latitude, reference_longitude, reference_altitude}, position);
    latitude = g.latitude;
    longitude = g.longitude;
    altitude = g.altitude;
}

void GpsModel::derive() {
    position_sigma = position_cep50 / kCepPerSigma;
    velocity_sigma = velocity_cep50 / kCepPerSigma;
    for (int i = 0; i < 3; ++i) {
        process_[i] = GaussMarkov{position_sigma, position_correlation_time};
        process_[i + 3] = GaussMarkov{velocity_sigma, velocity_correlation_time};
    }
}

void GpsModel::update_outputs(double, std::span<const double>) {}

void GpsModel::end_of_step(double t0, double t1, std::span<double>) {
    new_fix = false;
    // Samples: the inputs are the truth at t0.
    for (;;) {
        const double ts = start_time_ + static_cast<double>(next_sample_) * sample_period;
        if (!(ts <= t0 || at(ts, t0))) {
            if (require_aligned_steps && ts < t1 && !at(ts, t1))
                throw model::ModelError("GPS sample instant t = " + std::to_string(ts) +
                                        " s falls inside the communication step [" + std::to_string(t0) + ", " +
                                        std::to_string(t1) + "]: use a step that divides sample_period and latency, "
                                        "or set require_aligned_steps = false to accept quantised timing");
            break;
        }
        if (next_sample_ > 0 && errors_on)
            for (int i = 0; i < 6; ++i) error_[i] = process_[i].next(error_[i], sample_period, rng_);
        Fix f{t0 + latency, t0, {}};
        for (int i = 0; i < 3; ++i) {
            f.value[i] = true_position[i] + error_[i];
            f.value[i + 3] = true_velocity[i] + error_[i + 3];
        }
        pending_.push_back(f);
        ++next_sample_;
    }
    // Deliveries due by t1, in order.
    std::size_t done = 0;
    for (; done < pending_.size(); ++done) {
        const Fix& f = pending_[done];
        if (!(f.due <= t1 || at(f.due, t1))) break;
        if (require_aligned_steps && f.due > t0 && !at(f.due, t0) && !at(f.due, t1))
            throw model::ModelError("GPS fix due at t = " + std::to_string(f.due) +
                                    " s falls inside the communication step [" + std::to_string(t0) + ", " +
                                    std::to_string(t1) + "]: use a step that divides sample_period and latency, "
                                    "or set require_aligned_steps = false to accept quantised timing");
        deliver(f);
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
}

void GpsModel::deliver(const Fix& f) {
    for (int i = 0; i < 3; ++i) {
        position[i] = f.value[i];
        velocity[i] = f.value[i + 3];
    }
    const auto g = wgs84::from_ned({reference_latitude, reference_longitude, reference_altitude}, position);
    latitude = g.latitude;
    longitude = g.longitude;
    altitude = g.altitude;
    fix_time = f.time;
    ++fix_count;
    new_fix = fix_valid = true;
}

void GpsModel::archive(model::StateArchive& ar) {
    ar.io(start_time_);
    ar.io(next_sample_);
    rng_.archive(ar);
    ar.io(error_);
    ar.io(pending_);
    if (ar.restoring()) derive();  // parameters were restored before the model's own state
}

}  // namespace rotorsim::sensors
