#pragma once
// Strapdown IMU with an AHRS. The issue asks for it; the HIL paper has no IMU (seed note 4.4), so
// every default below is an estimate for a MEMS unit of the kind small helicopters carry, stated
// as such.
//
// Per axis (gyros x, y, z then accelerometers x, y, z, body FRD axes):
//   measured = (1 + s) truth + b + n,
//   s  scale-factor error, a constant drawn at start ~ N(0, scale_factor_sigma^2),
//   b  bias: turn-on value ~ N(0, bias_sigma^2), then a random walk b += K sqrt(dt) n',
//   n  white noise of density N: per sample sigma = N / sqrt(dt) (the average over dt).
// Sampled every sample_period from the truth at the communication point at the sample instant,
// delivered `latency` later (the same timing rules as Gps: aligned steps or quantised, see
// require_aligned_steps). The truth is the vehicle's body rates and specific force
// (a stationary level IMU reads f_z = -g). The earth's rotation (7.292115e-5 rad/s, WGS-84) is not
// added: the vehicle models fly over a flat, non-rotating earth, so it must not appear.
//
// AHRS (at the sample rate): the attitude quaternion is integrated from the measured rates
// (exactly for a constant rate over the sample), with a complementary levelling term
// w += (a x f_hat) / levelling_time_constant, a the measured and f_hat the expected direction of
// the specific force; it acts only while |f| is within 10 % of g (unaccelerated flight). Roll and
// pitch errors thus settle near bias x T, heading drifts with the z-gyro bias, as in a real unit.
// The first sample levels the AHRS from the accelerometers; the heading starts at initial_heading.
#include <array>
#include <cstdint>
#include <vector>

#include "math/random.hpp"
#include "model/model.hpp"

namespace rotorsim::sensors {

class ImuModel : public model::Model {
public:
    static constexpr double kStandardGravity = 9.80665;  // m/s^2 (CGPM 1901)
    // parameters (estimates: MEMS class)
    double sample_period = 0.01;             // s, 100 Hz
    double latency = 0.005;                  // s
    double gyro_bias_sigma = 4.8481368e-5;   // rad/s (10 deg/h)
    double gyro_bias_random_walk = 1e-5;     // rad/s/sqrt(s)
    double gyro_noise_density = 8.7266463e-5;  // rad/s/sqrt(Hz) (0.3 deg/sqrt(h) angle random walk)
    double gyro_scale_factor_sigma = 1e-3;   // - (1000 ppm)
    double accel_bias_sigma = 0.0098;        // m/s^2 (1 mg)
    double accel_bias_random_walk = 1e-4;    // m/s^2/sqrt(s)
    double accel_noise_density = 1e-3;       // m/s^2/sqrt(Hz) (~100 ug/sqrt(Hz))
    double accel_scale_factor_sigma = 1e-3;  // -
    double levelling_time_constant = 10.0;   // s
    double initial_heading = 0.0;            // rad
    bool errors_on = true;
    int seed = 1;
    bool require_aligned_steps = true;
    // inputs (truth, body FRD axes)
    std::array<double, 3> body_rate{};       // rad/s
    std::array<double, 3> specific_force{};  // m/s^2
    // outputs (held between samples)
    std::array<double, 3> gyro{};            // rad/s
    std::array<double, 3> accel{};           // m/s^2
    double roll = 0.0, pitch = 0.0, yaw = 0.0;  // rad, AHRS Euler 3-2-1
    double sample_time = 0.0;                // s, instant the delivered sample describes
    int sample_count = 0;

    void initialize(double start_time) override;
    void update_outputs(double t, std::span<const double> x) override;
    void end_of_step(double t0, double t1, std::span<double> x) override;
    void archive(model::StateArchive& ar) override;

    // For tests: current bias and scale-factor error of channel i (gyros 0-2, accelerometers 3-5).
    double bias(int i) const { return bias_[i]; }
    double scale_factor(int i) const { return scale_[i]; }

private:
    struct Sample {
        double due, time;
        std::array<double, 6> value;  // gyro x y z, accel x y z
        std::array<double, 3> euler;  // AHRS roll, pitch, yaw
    };
    Sample measure(double t);
    void ahrs_step(const std::array<double, 6>& m);
    bool at(double a, double b) const;

    double start_time_ = 0.0;
    std::int64_t next_sample_ = 0;
    math::Xoshiro256StarStar rng_;
    std::array<double, 6> bias_{}, scale_{};
    std::array<double, 4> q_{1, 0, 0, 0};  // AHRS attitude body -> earth, (w, x, y, z)
    bool ahrs_started_ = false;
    std::vector<Sample> pending_;
};

}  // namespace rotorsim::sensors
