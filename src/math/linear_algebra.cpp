#include "math/linear_algebra.hpp"

#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

namespace rotorsim::math {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
    if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalues: the QR iteration did not converge");
    return es.eigenvalues();
}

EigenDecomposition eigen_decomposition(const Eigen::MatrixXd& a) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(a, true);
    if (es.info() != Eigen::Success) throw std::runtime_error("eigen_decomposition: the QR iteration did not converge");
    return {es.eigenvalues(), es.eigenvectors()};
}

Eigen::VectorXd singular_values(const Eigen::MatrixXd& a) { return Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues(); }

Eigen::VectorXd solve_if_regular(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
    if (a.rows() != a.cols() || b.size() != a.rows()) throw std::invalid_argument("solve_if_regular: a must be square and b match it");
    Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
    if (lu.rank() < a.rows()) return {};
    return lu.solve(b);
}

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& a) { return a.exp(); }

Discretisation zero_order_hold(const Eigen::MatrixXd& F, const Eigen::MatrixXd& G, double h) {
    const Eigen::Index n = F.rows(), m = G.cols();
    if (F.cols() != n || G.rows() != n) throw std::invalid_argument("zero_order_hold: F must be n x n and G n x m");
    Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
    aug.topLeftCorner(n, n) = F * h;
    aug.topRightCorner(n, m) = G * h;
    const Eigen::MatrixXd e = matrix_exponential(aug);
    return {e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

}  // namespace rotorsim::math
