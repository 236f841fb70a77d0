#pragma once
// Discrete Kalman filter for one NED axis of a GPS-aided navigator, in the form of Brown & Hwang
// (Introduction to Random Signals and Applied Kalman Filtering, 2nd ed., Wiley 1992, ch. 5), as
// used by the HIL paper (Sudiyanto, Budiyono, Sutarto 2005, fig. 6):
//   K = P- H' (H P- H' + R)^-1,  x = x- + K (z - H x-),  P = (I - K H) P-,
//   x-(next) = Phi x,  P-(next) = Phi P Phi' + Q.
// The GPS errors are coloured (first-order Gauss-Markov), so, as Brown & Hwang do for coloured
// measurement noise, they are states of the filter:
//   x = [position, velocity, position error, velocity error]
//   position and velocity: white-noise acceleration (spectral density q),
//   errors: Gauss-Markov with the GPS sigma and correlation time,
//   z = [position + position error + w_p, velocity + velocity error + w_v], w white (small R).
#include <array>

namespace rotorsim::sensors {

struct GpsKalmanTuning {
    double acceleration_psd = 0.1;       // q, m^2/s^3
    double position_sigma = 0.0;         // m, GPS Gauss-Markov position error
    double position_tau = 0.5;           // s
    double velocity_sigma = 0.0;         // m/s
    double velocity_tau = 2.5;           // s
    double position_white_sigma = 0.01;  // m, white measurement noise
    double velocity_white_sigma = 0.001; // m/s
};

class GpsKalmanAxis {
public:
    using Vector = std::array<double, 4>;
    using Matrix = std::array<double, 16>;  // row-major 4 x 4

    // First fix: state from the measurement, covariance from the tuning (exact for this start).
    void start(const GpsKalmanTuning& k, double z_position, double z_velocity);
    // Propagate by dt >= 0, then update with a fix.
    void predict(const GpsKalmanTuning& k, double dt);
    void update(const GpsKalmanTuning& k, double z_position, double z_velocity);

    const Vector& state() const { return x_; }
    const Matrix& covariance() const { return p_; }
    // State and covariance propagated by dt without changing the filter (for outputs between fixes).
    void predicted(const GpsKalmanTuning& k, double dt, Vector& x, Matrix& p) const;

private:
    Vector x_{};
    Matrix p_{};
};

}  // namespace rotorsim::sensors
