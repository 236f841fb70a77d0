#pragma once
// Eigen-analysis of a linear model with the thesis's pole parameters (digest §11.1, eqs
// 6.17-6.33) and, for rigid-body models in Padfield's states, mode names.
//
//   damped frequency w = |Im l|, damping nu = -Re l, w_n = |l|, zeta = -Re l / w_n,
//   period 2 pi / w, time to half ln2 / |Re l| (stable), time to double ln2 / Re l (unstable),
//   time constant -1 / l (real poles).
//
// Naming (only when the state names include Padfield's u w q theta v p phi r [psi]): an
// eigenvector is split into a longitudinal (u w q theta), a lateral (v p phi r), a heading (psi)
// and a rotor share (any other state), with velocities divided by 10 m/s so that they weigh
// like angles. Then:
//   rotor share largest                 -> "rotor"
//   |l| < 1e-7                          -> "heading" (the free psi integrator) or "neutral"
//   longitudinal, oscillatory           -> lowest frequency "phugoid", others "short period"
//   longitudinal, real                  -> "heave subsidence" if w leads q and theta, else
//                                          "pitch subsidence"
//   lateral, oscillatory                -> least damped "Dutch roll", others "lateral oscillation"
//   lateral, real                       -> slowest "spiral", fastest with p/phi leading r
//                                          "roll subsidence", others "yaw subsidence"
// Strongly coupled modes take the name of the plane with the larger share, except that when no
// oscillation is predominantly longitudinal, the most longitudinal one (share >= 0.3; e.g. the
// nonuniform-inflow hover phugoid, thesis §6.3) is the phugoid. `longitudinal_share` says how
// coupled each mode is.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rotorsim::analysis {

struct Mode {
    std::complex<double> eigenvalue;    // for a complex pair, the one with Im > 0
    Eigen::VectorXcd eigenvector;       // largest (scaled) component = 1
    bool oscillatory = false;
    double natural_frequency = 0.0;     // |l|, rad/s
    double damped_frequency = 0.0;      // |Im l|, rad/s
    double damping_ratio = 0.0;         // -Re l / |l| (1 for a stable real pole, -1 unstable)
    double period = 0.0;                // s, infinity for a real pole
    double time_to_half = 0.0;          // s, infinity if not stable
    double time_to_double = 0.0;        // s, infinity if not unstable
    double time_constant = 0.0;         // -1/l for a real pole (negative if unstable), else 0
    double longitudinal_share = 0.0;    // of the rigid-body part of the scaled eigenvector
    std::string name;                   // see above; "mode" when states are not Padfield's
};

// All eigenvalues (complex pairs reported once), sorted by real part, most unstable first.
std::vector<Mode> modal_analysis(const Eigen::MatrixXd& a, const std::vector<std::string>& state_names = {});

// Raw eigenvalues of A, each pair twice, sorted by (real, imag).
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a);

}  // namespace rotorsim::analysis
