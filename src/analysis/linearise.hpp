#pragma once
// Linearisation x_dot = A x + B u of any explicit ODE about (x0, u0) by finite differences, and
// the quasi-static elimination of fast states (rotorsim::analysis).
//
// Perturbations are per variable (the thesis uses about 1 m/s and 0.1 rad; the helicopter
// specialisation uses the spec §10.2 values). Central differences by default; a variable may be
// marked one-sided (forward, or backward with a negative step) where the model is not smooth
// on both sides (a limit, a switch).
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "model/model.hpp"

namespace rotorsim::analysis {

struct LinearModel {
    Eigen::MatrixXd A, B;
    std::vector<std::string> state_names, input_names;
    Eigen::VectorXd x0, u0;  // the operating point (states and inputs of this model)
};

// x_dot = f(x, u) in whatever coordinates the caller chooses.
using StateFunction =
    std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& xdot)>;

struct Perturbation {
    double step = 1e-6;     // > 0; for one-sided differences the sign gives the side
    bool one_sided = false;
};

LinearModel linearise(const StateFunction& f, const Eigen::VectorXd& x0, const Eigen::VectorXd& u0,
                      const std::vector<Perturbation>& state_steps,
                      const std::vector<Perturbation>& input_steps);

// An input of a model::Model, addressed through its public member (e.g. &HelicopterModel::collective
// wrapped in a lambda).
struct ModelInput {
    std::string name;
    std::function<double&(model::Model&)> member;
    Perturbation perturbation;
};

// Linearise a model::Model in its own state coordinates at time t about x0 and the inputs'
// current values (restored afterwards). state_steps: one per state (empty: 1e-6 each, central).
LinearModel linearise_model(model::Model& m, double t, const Eigen::VectorXd& x0,
                            const std::vector<ModelInput>& inputs,
                            std::vector<Perturbation> state_steps = {},
                            std::vector<std::string> state_names = {});

// Quasi-static elimination of the states `fast` (their derivatives held at zero):
//   A_r = A11 - A12 A22^-1 A21,  B_r = B1 - A12 A22^-1 B2.
// Throws std::runtime_error if A22 is singular (the fast subsystem has no unique equilibrium).
LinearModel eliminate_quasi_static(const LinearModel& full, const std::vector<int>& fast);

// The sub-model with the states `keep` only (rows and columns), e.g. an uncoupled longitudinal set.
LinearModel select_states(const LinearModel& full, const std::vector<int>& keep);

}  // namespace rotorsim::analysis
