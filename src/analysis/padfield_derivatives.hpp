#pragma once
// Stability and control derivatives in Padfield's normalised form (Padfield ch. 4; thesis App. D):
//   X_i = (dX/dx_i)/m, Y_i, Z_i likewise;
//   L_i = (I_z dL/dx_i + I_xz dN/dx_i)/(I_x I_z - I_xz^2), M_i = (dM/dx_i)/I_y,
//   N_i = (I_xz dL/dx_i + I_x dN/dx_i)/(I_x I_z - I_xz^2)          (the "primed" derivatives).
// They are recovered from a linear model in Padfield's states by removing the rigid-body terms
// that are not aerodynamic: gravity (attitude columns), the kinematic terms (r v - q w, ...) and the
// gyroscopic terms -I^-1 (w x I w), all evaluated at the trim (u, v, w, p, q, r). The remainder of
// the u_dot, v_dot, w_dot rows is then exactly F/m differentiated, and of the p_dot, q_dot, r_dot rows
// exactly I^-1 M differentiated (which is the primed form above).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "analysis/linearise.hpp"

namespace rotorsim::analysis {

struct RigidBodyTrimState {
    double u = 0, v = 0, w = 0, p = 0, q = 0, r = 0;  // body axes, m/s, rad/s
    double ixx = 1, iyy = 1, izz = 1, ixz = 0;        // kg m^2 (Padfield sign of I_xz)
};

struct StabilityDerivatives {
    // Rows X Z M Y L N (Padfield's order of force/moment), columns u w q v p r.
    Eigen::Matrix<double, 6, 6> stability;
    // Rows X Z M Y L N, columns the model's inputs.
    Eigen::MatrixXd control;
    std::vector<std::string> input_names;
    // "X_u", "L_p", "M_theta1s" ...; throws std::out_of_range for an unknown name.
    double operator()(const std::string& name) const;
    static const std::vector<std::string>& force_names();  // X Z M Y L N
    static const std::vector<std::string>& state_names();  // u w q v p r
};

// `lin` must contain the states u w q v p r (by name; theta, phi, psi and others are ignored).
StabilityDerivatives padfield_derivatives(const LinearModel& lin, const RigidBodyTrimState& trim);

}  // namespace rotorsim::analysis
