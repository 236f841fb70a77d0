#pragma once
// GPS navigation filter of the HIL paper (fig. 6: a discrete Kalman filter after Brown & Hwang
// filtering the GPS outputs): three independent GpsKalmanAxis filters (north, east, down). It
// updates at each new GPS fix (detected by a change of gps_fix_count), at the fix's own time
// gps_fix_time, so the GPS latency is handled exactly, and between fixes outputs the estimate and
// covariance propagated to the current communication point. The paper gives no numbers for the
// filter: the defaults take the GPS error model of Gps.fmu (the paper's GPS table) and an
// estimated white-noise acceleration density (see the parameters).
#include <array>

#include "model/model.hpp"
#include "sensors/gps_kalman_axis.hpp"

namespace rotorsim::sensors {

class NavigationModel : public model::Model {
public:
    static constexpr double kFoot = 0.3048;
    // parameters (filter tuning)
    double position_cep50 = 0.65 * kFoot;     // m, GPS accuracy (HIL paper GPS table)
    double velocity_cep50 = 0.1 * kFoot;      // m/s (HIL paper GPS table)
    double position_correlation_time = 0.5;   // s (HIL paper GPS table)
    double velocity_correlation_time = 2.5;   // s (HIL paper GPS table)
    double acceleration_psd = 0.1;            // m^2/s^3, estimate: ~0.3 m/s rms velocity change per s
    double position_white_sigma = 0.01;       // m, estimate: small white part, keeps H P H' + R regular
    double velocity_white_sigma = 0.001;      // m/s, estimate: as above
    // inputs: the GPS outputs
    std::array<double, 3> gps_position{};     // m, NED
    std::array<double, 3> gps_velocity{};     // m/s, NED
    double gps_fix_time = 0.0;                // s
    int gps_fix_count = 0;
    // outputs at the communication point
    std::array<double, 3> position{};         // m
    std::array<double, 3> velocity{};         // m/s
    std::array<double, 3> position_variance{};           // m^2
    std::array<double, 3> velocity_variance{};           // m^2/s^2
    std::array<double, 3> position_velocity_covariance{};  // m^2/s
    int fixes_used = 0;
    bool estimate_valid = false;

    void initialize(double start_time) override;
    void update_outputs(double t, std::span<const double> x) override;
    void end_of_step(double t0, double t1, std::span<double> x) override;
    void archive(model::StateArchive& ar) override;

    const GpsKalmanAxis& axis(int i) const { return axes_[i]; }

private:
    void derive();
    GpsKalmanTuning tuning_;
    std::array<GpsKalmanAxis, 3> axes_{};
    double epoch_ = 0.0;  // time of the last fix used
    int last_count_ = 0;
};

}  // namespace rotorsim::sensors
