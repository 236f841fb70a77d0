#include "sensors/navigation_model.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace rotorsim::sensors {

namespace {
void require(bool ok, const char* name, double value, const char* rule) {
    if (!ok) throw model::ModelError(std::string("parameter ") + name + " = " + std::to_string(value) + " " + rule);
}
}  // namespace

void NavigationModel::initialize(double) {
    require(position_cep50 >= 0, "position_cep50", position_cep50, "must be >= 0");
    require(velocity_cep50 >= 0, "velocity_cep50", velocity_cep50, "must be >= 0");
    require(position_correlation_time > 0, "position_correlation_time", position_correlation_time, "must be > 0");
    require(velocity_correlation_time > 0, "velocity_correlation_time", velocity_correlation_time, "must be > 0");
    require(acceleration_psd >= 0, "acceleration_psd", acceleration_psd, "must be >= 0");
    // R > 0 keeps the innovation covariance invertible whatever the other settings.
    require(position_white_sigma > 0, "position_white_sigma", position_white_sigma, "must be > 0");
    require(velocity_white_sigma > 0, "velocity_white_sigma", velocity_white_sigma, "must be > 0");
    derive();
    axes_ = {};
    epoch_ = 0.0;
    last_count_ = 0;
    fixes_used = 0;
    estimate_valid = false;
    position = velocity = position_variance = velocity_variance = position_velocity_covariance = {};
}

void NavigationModel::derive() {
    const double cep_per_sigma = std::sqrt(2.0 * std::numbers::ln2);  // circular 2-D Gaussian
    tuning_ = GpsKalmanTuning{acceleration_psd,
                              position_cep50 / cep_per_sigma,
                              position_correlation_time,
                              velocity_cep50 / cep_per_sigma,
                              velocity_correlation_time,
                              position_white_sigma,
                              velocity_white_sigma};
}

void NavigationModel::update_outputs(double, std::span<const double>) {}

void NavigationModel::end_of_step(double, double t1, std::span<double>) {
    if (gps_fix_count != last_count_) {
        if (!estimate_valid) {
            for (int i = 0; i < 3; ++i) axes_[i].start(tuning_, gps_position[i], gps_velocity[i]);
            estimate_valid = true;
        } else {
            const double dt = gps_fix_time - epoch_;
            if (!(dt > 0))
                throw model::ModelError("input gps_fix_time = " + std::to_string(gps_fix_time) +
                                        " s did not advance past the last fix at " + std::to_string(epoch_) + " s");
            for (int i = 0; i < 3; ++i) {
                axes_[i].predict(tuning_, dt);
                axes_[i].update(tuning_, gps_position[i], gps_velocity[i]);
            }
        }
        epoch_ = gps_fix_time;
        last_count_ = gps_fix_count;
        ++fixes_used;
    }
    if (!estimate_valid) return;
    const double ahead = t1 - epoch_;
    if (!(ahead >= 0))
        throw model::ModelError("input gps_fix_time = " + std::to_string(epoch_) + " s lies after the communication point " +
                                std::to_string(t1) + " s");
    for (int i = 0; i < 3; ++i) {
        GpsKalmanAxis::Vector x;
        GpsKalmanAxis::Matrix p;
        axes_[i].predicted(tuning_, ahead, x, p);
        position[i] = x[0];
        velocity[i] = x[1];
        position_variance[i] = p[0];
        position_velocity_covariance[i] = p[1];
        velocity_variance[i] = p[5];
    }
}

void NavigationModel::archive(model::StateArchive& ar) {
    for (auto& a : axes_) ar.io(a);
    ar.io(epoch_);
    ar.io(last_count_);
    if (ar.restoring()) derive();
}

}  // namespace rotorsim::sensors
