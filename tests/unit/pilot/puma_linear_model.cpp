#include "puma_linear_model.hpp"

#include <cmath>
#include <numbers>

#include "analysis/helicopter_trim.hpp"
#include "analysis/linearise.hpp"
#include "math/rotation.hpp"
#include "vehicle/helicopter_model.hpp"

namespace rotorsim::pilot::test {

LinearModelData linearise_vehicle(const std::string& vehicle, double speed) {
    using vehicle::HelicopterModel;
    using vehicle::RigidBody;
    HelicopterModel m(vehicle::builtin_configuration(vehicle));
    m.initialize(0);
    analysis::FlightCondition fc;
    fc.speed = speed;
    const auto t = analysis::trim(m, fc);
    m.contact_mode = static_cast<int>(vehicle::ContactMode::none);

    const std::size_t ro = HelicopterModel::kRotorOffset;
    const std::size_t n_full = m.state_size();
    const int n_rotor = static_cast<int>(n_full - ro - 1);  // rotor states after psi1
    const int n = 9 + n_rotor;
    const auto names = m.state_names();
    std::vector<double> x(t.state), xdot(n_full);
    Eigen::VectorXd x0(n);
    x0.head<9>() << t.u, t.w, t.q, t.pitch, t.v, t.p, t.roll, t.r, 0.0;
    for (int i = 0; i < n_rotor; ++i) x0(9 + i) = t.state[ro + 1 + static_cast<std::size_t>(i)];
    Eigen::VectorXd u0(4);
    u0 << t.collective, t.longitudinal_cyclic, t.lateral_cyclic, t.tail_collective;
    auto f = [&](const Eigen::VectorXd& xl, const Eigen::VectorXd& ul, Eigen::VectorXd& d) {
        const math::EulerAngles e{xl(6), xl(3), xl(8)};
        const Eigen::Vector3d omega(xl(5), xl(2), xl(7));
        RigidBody::make_state(Eigen::Vector3d(xl(0), xl(4), xl(1)), omega, e,
                              Eigen::Vector3d(t.state[10], t.state[11], t.state[12]),
                              std::span<double, RigidBody::state_size>(x.data(), RigidBody::state_size));
        x[ro] = t.state[ro];
        for (int i = 0; i < n_rotor; ++i) x[ro + 1 + static_cast<std::size_t>(i)] = xl(9 + i);
        m.collective = ul(0), m.longitudinal_cyclic = ul(1), m.lateral_cyclic = ul(2), m.tail_collective = ul(3);
        m.derivatives(0.0, x, xdot);
        const Eigen::Vector3d er = math::euler_rates_from_body_rates(e, omega);
        d.resize(n);
        d.head<9>() << xdot[0], xdot[2], xdot[4], er.y(), xdot[1], xdot[3], er.x(), xdot[5], er.z();
        for (int i = 0; i < n_rotor; ++i) d(9 + i) = xdot[ro + 1 + static_cast<std::size_t>(i)];
    };
    using analysis::Perturbation;
    const double deg = std::numbers::pi / 180.0;
    std::vector<Perturbation> sx = {{0.2}, {0.2}, {0.01}, {0.01}, {0.2}, {0.01}, {0.01}, {0.01}, {0.01}};
    for (int i = 0; i < n_rotor; ++i) {
        const std::string& nm = names[ro + 1 + static_cast<std::size_t>(i)];
        if (nm.rfind("beta", 0) == 0)
            sx.push_back({nm.find("_dot") != std::string::npos ? 1e-2 : 1e-3});
        else
            sx.push_back({1e-3});
    }
    std::vector<Perturbation> su(4, Perturbation{0.25 * deg});
    const auto full = analysis::linearise(f, x0, u0, sx, su);
    std::vector<int> fast;
    for (int i = 9; i < n; ++i) fast.push_back(i);
    const auto steady = analysis::eliminate_quasi_static(full, fast);

    LinearModelData out;
    out.vehicle = vehicle;
    out.speed = speed;
    out.A = steady.A;
    out.B = steady.B;
    out.trim_state = x0.head<9>();
    out.trim_controls = u0;
    out.source = "tests/unit/pilot/puma_linear_model.cpp: analysis::trim level flight at sea level, psi1 = 0, "
                 "central differences (spec 10.2 steps), rotor states quasi-static";
    return out;
}

}  // namespace rotorsim::pilot::test
