#pragma once
// Tip-path-plane axes in rotor-frame (R) components (helicopter-model-spec.md §5.1, corrections B4).
// Rows: i_tpp forward, j_tpp towards psi = 90 deg, k_tpp the downward disc normal.
// beta1c > 0: rear of the disc up (disc tilted forward); beta1s > 0: psi = 90 deg side up.
#include <Eigen/Dense>

namespace rotorsim::rotor {

struct TipPathPlane {
    Eigen::Vector3d i, j, k;  // unit vectors, R components
};

inline TipPathPlane tip_path_plane(double beta1s, double beta1c) {
    const double s1s = std::sin(beta1s), c1s = std::cos(beta1s);
    const double s1c = std::sin(beta1c), c1c = std::cos(beta1c);
    const double n = std::sqrt(c1s * c1s * s1c * s1c + c1c * c1c);
    TipPathPlane t;
    t.i = Eigen::Vector3d(c1c, s1s * s1c * c1s, c1s * c1s * s1c) / n;
    t.j = Eigen::Vector3d(0.0, c1s, -s1s);
    t.k = Eigen::Vector3d(-s1c * c1s, c1c * s1s, c1c * c1s) / n;
    return t;
}

}  // namespace rotorsim::rotor
