#include "sensors/gps_kalman_axis.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace rotorsim::sensors {

namespace {

using M4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
using V4 = Eigen::Matrix<double, 4, 1>;

// Transition and process noise over dt (exact discretisations of the continuous models).
void transition(const GpsKalmanTuning& k, double dt, M4& phi, M4& q) {
    const double fp = std::exp(-dt / k.position_tau), fv = std::exp(-dt / k.velocity_tau);
    phi.setZero();
    phi(0, 0) = 1;
    phi(0, 1) = dt;
    phi(1, 1) = 1;
    phi(2, 2) = fp;
    phi(3, 3) = fv;
    q.setZero();
    q(0, 0) = k.acceleration_psd * dt * dt * dt / 3;
    q(0, 1) = q(1, 0) = k.acceleration_psd * dt * dt / 2;
    q(1, 1) = k.acceleration_psd * dt;
    q(2, 2) = k.position_sigma * k.position_sigma * (1 - fp * fp);
    q(3, 3) = k.velocity_sigma * k.velocity_sigma * (1 - fv * fv);
}

}  // namespace

void GpsKalmanAxis::start(const GpsKalmanTuning& k, double zp, double zv) {
    x_ = {zp, zv, 0.0, 0.0};
    // Errors of that start: position - zp = -(e_p + w_p), e_p - 0 = e_p; likewise for velocity.
    const double sp2 = k.position_sigma * k.position_sigma, sv2 = k.velocity_sigma * k.velocity_sigma;
    Eigen::Map<M4> p(p_.data());
    p.setZero();
    p(0, 0) = sp2 + k.position_white_sigma * k.position_white_sigma;
    p(1, 1) = sv2 + k.velocity_white_sigma * k.velocity_white_sigma;
    p(2, 2) = sp2;
    p(3, 3) = sv2;
    p(0, 2) = p(2, 0) = -sp2;
    p(1, 3) = p(3, 1) = -sv2;
}

void GpsKalmanAxis::predicted(const GpsKalmanTuning& k, double dt, Vector& x, Matrix& p) const {
    M4 phi, q;
    transition(k, dt, phi, q);
    Eigen::Map<V4>(x.data()) = phi * Eigen::Map<const V4>(x_.data());
    const M4 pn = phi * Eigen::Map<const M4>(p_.data()) * phi.transpose() + q;
    Eigen::Map<M4>(p.data()) = 0.5 * (pn + pn.transpose());
}

void GpsKalmanAxis::predict(const GpsKalmanTuning& k, double dt) {
    Vector x;
    Matrix p;
    predicted(k, dt, x, p);
    x_ = x;
    p_ = p;
}

void GpsKalmanAxis::update(const GpsKalmanTuning& k, double zp, double zv) {
    Eigen::Matrix<double, 2, 4> h;
    h << 1, 0, 1, 0,  //
        0, 1, 0, 1;
    Eigen::Matrix2d r = Eigen::Matrix2d::Zero();
    r(0, 0) = k.position_white_sigma * k.position_white_sigma;
    r(1, 1) = k.velocity_white_sigma * k.velocity_white_sigma;
    Eigen::Map<V4> x(x_.data());
    Eigen::Map<M4> p(p_.data());
    const Eigen::Matrix<double, 4, 2> gain = p * h.transpose() * (h * p * h.transpose() + r).inverse();
    x += gain * (Eigen::Vector2d(zp, zv) - h * x);
    const M4 pn = (M4::Identity() - gain * h) * p;
    p = 0.5 * (pn + pn.transpose());
}

}  // namespace rotorsim::sensors
