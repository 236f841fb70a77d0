#include "sensors/imu_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "math/rotation.hpp"

namespace rotorsim::sensors {

namespace {

void require(bool ok, const char* name, double value, const char* rule) {
    if (!ok) throw model::ModelError(std::string("parameter ") + name + " = " + std::to_string(value) + " " + rule);
}

std::string misaligned(const char* what, double t, double t0, double t1) {
    return std::string("IMU ") + what + " at t = " + std::to_string(t) + " s falls inside the communication step [" +
           std::to_string(t0) + ", " + std::to_string(t1) +
           "]: use a step that divides sample_period and latency, or set require_aligned_steps = false";
}

}  // namespace

bool ImuModel::at(double a, double b) const { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }

void ImuModel::initialize(double start_time) {
    require(sample_period > 0, "sample_period", sample_period, "must be > 0");
    require(latency >= 0, "latency", latency, "must be >= 0");
    require(gyro_bias_sigma >= 0, "gyro_bias_sigma", gyro_bias_sigma, "must be >= 0");
    require(gyro_bias_random_walk >= 0, "gyro_bias_random_walk", gyro_bias_random_walk, "must be >= 0");
    require(gyro_noise_density >= 0, "gyro_noise_density", gyro_noise_density, "must be >= 0");
    require(gyro_scale_factor_sigma >= 0, "gyro_scale_factor_sigma", gyro_scale_factor_sigma, "must be >= 0");
    require(accel_bias_sigma >= 0, "accel_bias_sigma", accel_bias_sigma, "must be >= 0");
    require(accel_bias_random_walk >= 0, "accel_bias_random_walk", accel_bias_random_walk, "must be >= 0");
    require(accel_noise_density >= 0, "accel_noise_density", accel_noise_density, "must be >= 0");
    require(accel_scale_factor_sigma >= 0, "accel_scale_factor_sigma", accel_scale_factor_sigma, "must be >= 0");
    require(levelling_time_constant > 0, "levelling_time_constant", levelling_time_constant, "must be > 0");
    start_time_ = start_time;
    rng_.reseed(static_cast<std::uint64_t>(static_cast<std::uint32_t>(seed)));
    // Fixed draw order (biases, then scale factors) so a seed means the same unit whatever else.
    for (int i = 0; i < 6; ++i) bias_[i] = (i < 3 ? gyro_bias_sigma : accel_bias_sigma) * rng_.normal();
    for (int i = 0; i < 6; ++i) scale_[i] = (i < 3 ? gyro_scale_factor_sigma : accel_scale_factor_sigma) * rng_.normal();
    if (!errors_on) bias_ = scale_ = {};
    next_sample_ = 0;
    pending_.clear();
    q_ = {1, 0, 0, 0};
    ahrs_started_ = false;
    gyro = accel = {};
    roll = pitch = 0.0;
    yaw = initial_heading;
    sample_time = 0.0;
    sample_count = 0;
}

void ImuModel::update_outputs(double, std::span<const double>) {}

ImuModel::Sample ImuModel::measure(double t) {
    Sample s{t + latency, t, {}, {}};
    const double dt = sample_period;
    for (int i = 0; i < 6; ++i) {
        const bool g = i < 3;
        const double truth = g ? body_rate[i] : specific_force[i - 3];
        // Always draw both deviates: the stream does not depend on which errors are switched on.
        const double white = rng_.normal(), walk = rng_.normal();
        double m = truth;
        if (errors_on) {
            m = (1.0 + scale_[i]) * truth + bias_[i] + (g ? gyro_noise_density : accel_noise_density) / std::sqrt(dt) * white;
            bias_[i] += (g ? gyro_bias_random_walk : accel_bias_random_walk) * std::sqrt(dt) * walk;
        }
        s.value[i] = m;
    }
    ahrs_step(s.value);
    const Eigen::Matrix3d r = Eigen::Quaterniond(q_[0], q_[1], q_[2], q_[3]).toRotationMatrix();
    s.euler = {std::atan2(r(2, 1), r(2, 2)), -std::asin(std::clamp(r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
    return s;
}

void ImuModel::ahrs_step(const std::array<double, 6>& m) {
    const Eigen::Vector3d w(m[0], m[1], m[2]), f(m[3], m[4], m[5]);
    if (!ahrs_started_) {
        // Coarse levelling from the accelerometers (stationary or unaccelerated start).
        const math::EulerAngles e{std::atan2(-f.y(), -f.z()), std::atan2(f.x(), std::hypot(f.y(), f.z())),
                                  initial_heading};
        const Eigen::Quaterniond q(math::dcm_body_to_earth(e));
        q_ = {q.w(), q.x(), q.y(), q.z()};
        ahrs_started_ = true;
        return;
    }
    Eigen::Quaterniond q(q_[0], q_[1], q_[2], q_[3]);
    Eigen::Vector3d wc = w;
    const double fn = f.norm();
    if (std::abs(fn - kStandardGravity) < 0.1 * kStandardGravity) {
        const Eigen::Vector3d expected = q.toRotationMatrix().transpose() * Eigen::Vector3d(0, 0, -1);
        wc += (f / fn).cross(expected) / levelling_time_constant;
    }
    const double angle = wc.norm() * sample_period;
    if (angle > 0) q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, wc.normalized()));
    q.normalize();
    q_ = {q.w(), q.x(), q.y(), q.z()};
}

void ImuModel::end_of_step(double t0, double t1, std::span<double>) {
    for (;;) {
        const double ts = start_time_ + static_cast<double>(next_sample_) * sample_period;
        if (!(ts <= t0 || at(ts, t0))) {
            if (require_aligned_steps && ts < t1 && !at(ts, t1))
                throw model::ModelError(misaligned("sample instant", ts, t0, t1));
            break;
        }
        pending_.push_back(measure(t0));
        ++next_sample_;
    }
    std::size_t done = 0;
    for (; done < pending_.size(); ++done) {
        const Sample& s = pending_[done];
        if (!(s.due <= t1 || at(s.due, t1))) break;
        if (require_aligned_steps && s.due > t0 && !at(s.due, t0) && !at(s.due, t1))
            throw model::ModelError(misaligned("delivery", s.due, t0, t1));
        for (int i = 0; i < 3; ++i) gyro[i] = s.value[i], accel[i] = s.value[i + 3];
        roll = s.euler[0];
        pitch = s.euler[1];
        yaw = s.euler[2];
        sample_time = s.time;
        ++sample_count;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
}

void ImuModel::archive(model::StateArchive& ar) {
    ar.io(start_time_);
    ar.io(next_sample_);
    rng_.archive(ar);
    ar.io(bias_);
    ar.io(scale_);
    ar.io(q_);
    ar.io(ahrs_started_);
    ar.io(pending_);
}

}  // namespace rotorsim::sensors
