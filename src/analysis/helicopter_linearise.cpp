#include "analysis/helicopter_linearise.hpp"

#include <cmath>
#include <numbers>

#include "math/rotation.hpp"

namespace rotorsim::analysis {

using vehicle::HelicopterModel;
using vehicle::RigidBody;

const std::vector<std::string>& padfield_state_names() {
    static const std::vector<std::string> n{"u", "w", "q", "theta", "v", "p", "phi", "r", "psi"};
    return n;
}

LinearModel without_heading(const LinearModel& nine) {
    std::vector<int> keep;
    for (int i = 0; i < static_cast<int>(nine.A.rows()); ++i)
        if (nine.state_names.size() != static_cast<std::size_t>(nine.A.rows()) ||
            nine.state_names[static_cast<std::size_t>(i)] != "psi")
            keep.push_back(i);
    return select_states(nine, keep);
}

HelicopterLinearisation linearise_helicopter(HelicopterModel& m, const TrimResult& t,
                                             const HelicopterLinearisationOptions& o) {
    const std::size_t ro = HelicopterModel::kRotorOffset;
    const std::size_t n_full = m.state_size();
    const int n_rotor = static_cast<int>(n_full - ro - 1);  // rotor states without psi1, plus lambda_T
    const int n = 9 + n_rotor;
    const auto full_names = m.state_names();

    const int saved_contact = m.contact_mode;
    m.contact_mode = static_cast<int>(vehicle::ContactMode::none);
    const double saved[4] = {m.collective, m.longitudinal_cyclic, m.lateral_cyclic, m.tail_collective};

    std::vector<double> x(t.state), xdot(n_full);
    Eigen::VectorXd x0(n);
    x0.head<9>() << t.u, t.w, t.q, t.pitch, t.v, t.p, t.roll, t.r, t.condition.heading;
    for (int i = 0; i < n_rotor; ++i) x0(9 + i) = t.state[ro + 1 + static_cast<std::size_t>(i)];
    Eigen::Vector4d u0(t.collective, t.longitudinal_cyclic, t.lateral_cyclic, t.tail_collective);

    auto f = [&](const Eigen::VectorXd& xl, const Eigen::VectorXd& ul, Eigen::VectorXd& d) {
        const math::EulerAngles e{xl(6), xl(3), xl(8)};
        RigidBody::make_state(Eigen::Vector3d(xl(0), xl(4), xl(1)), Eigen::Vector3d(xl(5), xl(2), xl(7)), e,
                              Eigen::Vector3d(t.state[10], t.state[11], t.state[12]),
                              std::span<double, RigidBody::state_size>(x.data(), RigidBody::state_size));
        x[ro] = t.state[ro];
        for (int i = 0; i < n_rotor; ++i) x[ro + 1 + static_cast<std::size_t>(i)] = xl(9 + i);
        m.collective = ul(0), m.longitudinal_cyclic = ul(1), m.lateral_cyclic = ul(2), m.tail_collective = ul(3);
        if (o.revolution_average_samples > 0) {
            const double passage = 2.0 * std::numbers::pi / m.configuration().main_rotor.blade_count;
            std::vector<double> sum(n_full, 0.0);
            for (int k = 0; k < o.revolution_average_samples; ++k) {
                x[ro] = t.state[ro] + passage * k / o.revolution_average_samples;
                m.derivatives(0.0, x, xdot);
                for (std::size_t i = 0; i < n_full; ++i) sum[i] += xdot[i] / o.revolution_average_samples;
            }
            x[ro] = t.state[ro];
            xdot = sum;
        } else {
            m.derivatives(0.0, x, xdot);
        }
        const Eigen::Vector3d er = math::euler_rates_from_body_rates(e, Eigen::Vector3d(xl(5), xl(2), xl(7)));
        d.resize(n);
        d.head<9>() << xdot[0], xdot[2], xdot[4], er.y(), xdot[1], xdot[3], er.x(), xdot[5], er.z();
        for (int i = 0; i < n_rotor; ++i) d(9 + i) = xdot[ro + 1 + static_cast<std::size_t>(i)];
    };
    auto step = [&](double h) { return Perturbation{h, o.one_sided}; };
    std::vector<Perturbation> sx = {step(o.velocity_step), step(o.velocity_step), step(o.rate_step),
                                    step(o.angle_step),    step(o.velocity_step), step(o.rate_step),
                                    step(o.angle_step),    step(o.rate_step),     step(o.angle_step)};
    for (int i = 0; i < n_rotor; ++i) {
        const std::string& nm = full_names[ro + 1 + static_cast<std::size_t>(i)];
        if (nm.rfind("beta", 0) == 0) sx.push_back(step(nm.find("_dot") != std::string::npos ? o.flap_rate_step : o.flap_step));
        else sx.push_back(step(o.inflow_step));
    }
    std::vector<Perturbation> su(4, step(o.control_step));

    HelicopterLinearisation out;
    try {
        out.unsteady = linearise(f, x0, u0, sx, su);
    } catch (...) {
        m.contact_mode = saved_contact;
        m.collective = saved[0], m.longitudinal_cyclic = saved[1], m.lateral_cyclic = saved[2], m.tail_collective = saved[3];
        throw;
    }
    m.contact_mode = saved_contact;
    m.collective = saved[0], m.longitudinal_cyclic = saved[1], m.lateral_cyclic = saved[2], m.tail_collective = saved[3];

    out.unsteady.state_names = padfield_state_names();
    for (int i = 0; i < n_rotor; ++i) out.unsteady.state_names.push_back(full_names[ro + 1 + static_cast<std::size_t>(i)]);
    out.unsteady.input_names = {"theta0", "theta1s", "theta1c", "theta_T"};
    std::vector<int> fast;
    for (int i = 9; i < n; ++i) fast.push_back(i);
    out.steady = eliminate_quasi_static(out.unsteady, fast);
    out.trim_state = {t.u, t.v, t.w, t.p, t.q, t.r, m.ixx, m.iyy, m.izz, m.ixz};
    out.derivatives = padfield_derivatives(out.steady, out.trim_state);
    out.unsteady_derivatives = padfield_derivatives(out.unsteady, out.trim_state);
    return out;
}

}  // namespace rotorsim::analysis
