#pragma once
// GPS receiver after the HIL paper (Sudiyanto, Budiyono, Sutarto 2005, GPS table, which cites
// Perhinschi & Prasad): true earth position and velocity sampled at 5 Hz, delivered 0.075 s later,
// with per-axis first-order Gauss-Markov errors (accuracy 0.65 ft for position and 0.1 ft/s for
// velocity as CEP50, correlation times 0.5 s and 2.5 s). Outputs are held between fixes.
//
// Timing in co-simulation: the truth inputs are known at communication points only. A sample due
// at t_s is taken from the inputs of the first communication point at or after t_s, and a fix is
// delivered at the first communication point at or after (sample time + latency). With
// require_aligned_steps (default) a step that would move either instant off a communication
// point is refused with a reason, so timing is exact; any step dividing 0.025 s qualifies for the
// defaults. Without it, sampling and delivery are quantised to the communication grid (late by
// less than one step), and fix_time reports the instant actually sampled.
#include <array>
#include <cstdint>
#include <vector>

#include "math/random.hpp"
#include "model/model.hpp"
#include "sensors/gauss_markov.hpp"

namespace rotorsim::sensors {

class GpsModel : public model::Model {
public:
    // 1 ft = 0.3048 m exactly; CEP50 of a circular 2-D Gaussian = sigma sqrt(2 ln 2).
    static constexpr double kFoot = 0.3048;

    // parameters
    double sample_period = 0.2;                     // s, 5 Hz (HIL paper)
    double latency = 0.075;                         // s (HIL paper)
    double position_cep50 = 0.65 * kFoot;           // m, 0.65 ft (HIL paper "accuracy")
    double velocity_cep50 = 0.1 * kFoot;            // m/s, 0.1 ft/s (HIL paper, printed "ft")
    double position_correlation_time = 0.5;         // s (HIL paper "a")
    double velocity_correlation_time = 2.5;         // s (HIL paper "a")
    bool errors_on = true;
    int seed = 1;
    bool require_aligned_steps = true;
    double reference_latitude = 0.0;                // rad, WGS-84 origin of the NED frame
    double reference_longitude = 0.0;               // rad
    double reference_altitude = 0.0;                // m above the ellipsoid
    // calculated parameters: per-axis error standard deviations
    double position_sigma = 0.0;                    // m
    double velocity_sigma = 0.0;                    // m/s
    // inputs: truth in the local NED frame
    std::array<double, 3> true_position{};          // m
    std::array<double, 3> true_velocity{};          // m/s
    // outputs (held between fixes)
    std::array<double, 3> position{};               // m, NED
    std::array<double, 3> velocity{};               // m/s, NED
    double latitude = 0.0, longitude = 0.0, altitude = 0.0;  // rad, rad, m
    double fix_time = 0.0;                          // s, instant the delivered fix describes
    int fix_count = 0;
    bool new_fix = false;                           // a fix was delivered in the last step
    bool fix_valid = false;                         // at least one fix delivered

    void initialize(double start_time) override;
    void update_outputs(double t, std::span<const double> x) override;
    void end_of_step(double t0, double t1, std::span<double> x) override;
    void archive(model::StateArchive& ar) override;

    // The current errors (for tests): position N, E, D then velocity N, E, D.
    const std::array<double, 6>& errors() const { return error_; }

private:
    struct Fix {
        double due;    // delivery time
        double time;   // sample instant
        std::array<double, 6> value;
    };
    void derive();
    void deliver(const Fix& f);
    bool at(double a, double b) const;

    double start_time_ = 0.0;
    std::int64_t next_sample_ = 0;    // index of the next sample instant start + k T
    math::Xoshiro256StarStar rng_;
    std::array<double, 6> error_{};
    std::vector<Fix> pending_;
    std::array<GaussMarkov, 6> process_{};
};

}  // namespace rotorsim::sensors
