#pragma once
// Damped Newton solver for square nonlinear systems f(x) = 0 with a numerical Jacobian
// (rotorsim::analysis; the thesis's "one generic trim routine for any subsystem", ch. 8).
//
// * Unknowns are scaled: the solver works on z = x / unknown_scale, so that a step limit and the
//   Jacobian condition mean the same for an angle in rad and an inflow ratio.
// * Residuals are weighted: convergence is max_i |f_i| / residual_scale_i <= tolerance.
// * Jacobian by central differences (one-sided option), perturbation per unknown.
// * Step: full Newton step, clipped so that no unknown moves more than max_step_i, then a
//   backtracking line search on the weighted 2-norm (halving, Armijo-like sufficient decrease).
// * Failure is reported, never hidden: iterations, every final residual by name, the worst
//   one, and the condition number of the weighted, scaled Jacobian (a fold or a singular
//   Jacobian shows as a huge condition number).
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace rotorsim::analysis {

using ResidualFunction = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& f)>;

struct NewtonOptions {
    double tolerance = 1e-9;          // on max_i |f_i| / residual_scale_i
    int max_iterations = 40;
    Eigen::VectorXd perturbation;     // Jacobian step per unknown (default 1e-6 * max(1, |x_i|))
    Eigen::VectorXd unknown_scale;    // typical size of each unknown (default 1)
    Eigen::VectorXd residual_scale;   // typical size of each residual (default 1)
    Eigen::VectorXd max_step;         // largest change of each unknown per iteration (default inf)
    bool central_differences = true;
    int max_line_search = 12;         // halvings of the step before giving up
    int jacobian_reuse = 0;           // iterations that may reuse the last Jacobian (0: always new)
    std::vector<std::string> unknown_names;
    std::vector<std::string> residual_names;
};

struct NewtonResult {
    bool converged = false;
    int iterations = 0;
    int function_evaluations = 0;
    Eigen::VectorXd x;                 // final unknowns
    Eigen::VectorXd residual;          // f(x), unweighted
    double weighted_max = 0.0;         // max_i |f_i| / residual_scale_i
    int worst_residual = -1;           // index of that maximum
    double jacobian_condition = 0.0;   // of the last weighted, scaled Jacobian (2-norm)
    std::vector<double> history;       // weighted_max after each iteration (first entry: start)
    std::string message;               // "converged ..." or why not, naming the worst residual
};

// Numerical Jacobian J_ij = d f_i / d x_j (central or forward differences). `f0` is f(x)
// (used by forward differences only). Counts evaluations into *evaluations when given.
Eigen::MatrixXd numerical_jacobian(const ResidualFunction& f, const Eigen::VectorXd& x,
                                   const Eigen::VectorXd& perturbation, bool central,
                                   const Eigen::VectorXd& f0, int* evaluations = nullptr);

NewtonResult solve_newton(const ResidualFunction& f, const Eigen::VectorXd& x0,
                          const NewtonOptions& options);

}  // namespace rotorsim::analysis
