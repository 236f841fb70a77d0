#include "vehicle/rigid_body.hpp"

#include "model/model.hpp"

namespace rotorsim::vehicle {

Eigen::Matrix3d inertia_tensor(const MassProperties& m) {
    Eigen::Matrix3d i;
    i << m.Ixx, 0.0, -m.Ixz,
         0.0, m.Iyy, 0.0,
         -m.Ixz, 0.0, m.Izz;
    return i;
}

RigidBody::RigidBody(const MassProperties& m, double gravity, double k_n) : m_(m), g_(gravity), k_n_(k_n) {
    if (!(m.mass > 0.0)) throw model::ModelError("RigidBody: mass must be > 0");
    if (!(m.Ixx > 0.0 && m.Iyy > 0.0 && m.Izz > 0.0))
        throw model::ModelError("RigidBody: Ixx, Iyy, Izz must be > 0");
    const double delta = m.Ixx * m.Izz - m.Ixz * m.Ixz;
    if (!(delta > 0.0)) throw model::ModelError("RigidBody: Ixx*Izz - Ixz^2 must be > 0");
    // Principal moments of a real body satisfy the triangle inequalities; with I_xz the x-z block is
    // checked through its eigenvalues.
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_tensor(m)).eigenvalues();
    const double tol = 1e-9 * ev.sum();
    if (ev[0] + ev[1] < ev[2] - tol || ev[1] + ev[2] < ev[0] - tol || ev[0] + ev[2] < ev[1] - tol)
        throw model::ModelError("RigidBody: principal inertias violate the triangle inequality");
    inv_delta_ = 1.0 / delta;
}

Vec3 RigidBody::linear_acceleration(const Vec3& vel, const Vec3& w, const Vec3& f, const Vec3& gb) const {
    const double u = vel.x(), v = vel.y(), ww = vel.z();
    const double p = w.x(), q = w.y(), r = w.z();
    const double im = 1.0 / m_.mass;
    return {f.x() * im + gb.x() + r * v - q * ww,
            f.y() * im + gb.y() + p * ww - r * u,
            f.z() * im + gb.z() + q * u - p * v};
}

Vec3 RigidBody::angular_acceleration(const Vec3& w, const Vec3& mom) const {
    const double p = w.x(), q = w.y(), r = w.z();
    const double Ixx = m_.Ixx, Iyy = m_.Iyy, Izz = m_.Izz, Ixz = m_.Ixz;
    const double lp = mom.x() + (Iyy - Izz) * q * r + Ixz * p * q;
    const double np = mom.z() + (Ixx - Iyy) * p * q - Ixz * q * r;
    return {(Izz * lp + Ixz * np) * inv_delta_,
            (mom.y() + (Izz - Ixx) * r * p + Ixz * (r * r - p * p)) / Iyy,
            (Ixx * np + Ixz * lp) * inv_delta_};
}

void RigidBody::derivatives(std::span<const double, state_size> x, const Loads& total,
                            std::span<double, state_size> xdot) const {
    const Vec3 vel(x[kU], x[kV], x[kW]);
    const Vec3 w(x[kP], x[kQ], x[kR]);
    const math::Quaternion eta(x[kEta0], x[kEta1], x[kEta2], x[kEta3]);
    const Eigen::Matrix3d c_be = math::dcm_earth_to_body(eta);
    const Vec3 a = linear_acceleration(vel, w, total.force, gravity_body(c_be));
    const Vec3 wd = angular_acceleration(w, total.moment);
    const math::Quaternion etad = math::quaternion_derivative(eta, w, k_n_);
    const Vec3 rd = c_be.transpose() * vel;
    for (int i = 0; i < 3; ++i) {
        xdot[kU + i] = a[i];
        xdot[kP + i] = wd[i];
        xdot[kX + i] = rd[i];
    }
    for (int i = 0; i < 4; ++i) xdot[kEta0 + i] = etad[i];
}

Vec3 RigidBody::angular_momentum_earth(std::span<const double, state_size> x) const {
    const math::Quaternion eta(x[kEta0], x[kEta1], x[kEta2], x[kEta3]);
    const Vec3 w(x[kP], x[kQ], x[kR]);
    return math::dcm_earth_to_body(eta).transpose() * (inertia_tensor(m_) * w);
}

void RigidBody::make_state(const Vec3& vel, const Vec3& w, const math::EulerAngles& att, const Vec3& pos,
                           std::span<double, state_size> x) {
    const math::Quaternion eta = math::quaternion_from_euler(att);
    for (int i = 0; i < 3; ++i) {
        x[kU + i] = vel[i];
        x[kP + i] = w[i];
        x[kX + i] = pos[i];
    }
    for (int i = 0; i < 4; ++i) x[kEta0 + i] = eta[i];
}

}  // namespace rotorsim::vehicle
