#pragma once
// Dense eigen-analysis and the matrix exponential, compiled once for the whole library. Eigen's
// decompositions are header templates that cost seconds of compile time in every file that
// instantiates them; everything that needs them calls these (dynamic-size) functions instead.
#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace rotorsim::math {

// Eigenvalues of a real square matrix (unsorted, as Eigen's real Schur method returns them).
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a);

// Eigenvalues and right eigenvectors (column i belongs to value i).
struct EigenDecomposition {
    Eigen::VectorXcd values;
    Eigen::MatrixXcd vectors;
};
EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& a);

// Singular values, largest first.
Eigen::VectorXd singular_values(const Eigen::MatrixXd& a);

// The solution of the square system a x = b, or an empty vector when a is rank deficient
// (full-pivoting LU, rank by Eigen's default threshold).
Eigen::VectorXd solve_if_regular(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

// exp(a) (Padé approximation with scaling and squaring, Eigen's MatrixFunctions).
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& a);

// Zero-order-hold discretisation of x' = F x + G u over a step h: x+ = Phi x + Gamma u, exactly.
struct Discretisation {
    Eigen::MatrixXd Phi, Gamma;
};
Discretisation zero_order_hold(const Eigen::MatrixXd& F, const Eigen::MatrixXd& G, double h);

}  // namespace rotorsim::math
