#include "analysis/helicopter_trim.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "analysis/newton.hpp"
#include "math/quaternion.hpp"
#include "math/rotation.hpp"

namespace rotorsim::analysis {

using vehicle::HelicopterModel;
using vehicle::RigidBody;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Indices into the trim unknown vector.
enum : int { kTheta0 = 0, kTheta1s, kTheta1c, kThetaT, kRoll, kPitch, kBeta0, kBeta1s, kBeta1c, kLambda0 };

struct Layout {
    int n_inflow = 1;         // 1 or 3 main-rotor inflow states
    int size() const { return kLambda0 + n_inflow + 1; }
    int lambda_t() const { return kLambda0 + n_inflow; }
};

// Restores a member on scope exit.
template <class T>
struct Restore {
    T& ref;
    T saved;
    explicit Restore(T& r) : ref(r), saved(r) {}
    ~Restore() { ref = saved; }
};

class TrimProblem {
public:
    TrimProblem(HelicopterModel& m, const FlightCondition& fc, int average_samples)
        : m_(m), fc_(fc), samples_(average_samples) {
        nr_ = m.tail_inflow_index() - HelicopterModel::kRotorOffset;
        layout_.n_inflow = static_cast<int>(nr_) - 7;
        x_.assign(m.state_size(), 0.0);
        xdot_.assign(m.state_size(), 0.0);
        omega_ = m.configuration().main_rotor.rotor_speed;
        omega_t_ = m.configuration().tail_rotor.rotor_speed;
    }
    const Layout& layout() const { return layout_; }
    int n() const { return layout_.size(); }

    // Full state from the unknowns.
    const std::vector<double>& state(const Eigen::VectorXd& z) {
        const double phi = z(kRoll), theta = z(kPitch);
        const Eigen::Vector3d va = trim_body_velocity(fc_.speed, fc_.gamma, fc_.chi, phi, theta);
        const double pd = fc_.turn_rate;
        const Eigen::Vector3d omega(-pd * std::sin(theta), pd * std::cos(theta) * std::sin(phi),
                                    pd * std::cos(theta) * std::cos(phi));
        const math::EulerAngles e{phi, theta, fc_.heading};
        const Eigen::Matrix3d c_be = math::dcm_body_to_earth(e).transpose();
        const Eigen::Vector3d vel = va + c_be * Eigen::Vector3d(m_.wind_north, m_.wind_east, m_.wind_down);
        RigidBody::make_state(vel, omega, e, Eigen::Vector3d(0.0, 0.0, -fc_.altitude),
                              std::span<double, RigidBody::state_size>(x_.data(), RigidBody::state_size));
        double* rot = x_.data() + HelicopterModel::kRotorOffset;
        rot[0] = fc_.psi1;
        rot[1] = z(kBeta0), rot[2] = z(kBeta1s), rot[3] = z(kBeta1c);
        rot[4] = rot[5] = rot[6] = 0.0;
        for (int i = 0; i < layout_.n_inflow; ++i) rot[7 + i] = z(kLambda0 + i);
        x_[m_.tail_inflow_index()] = z(layout_.lambda_t());
        return x_;
    }
    void set_controls(const Eigen::VectorXd& z) {
        m_.collective = z(kTheta0);
        m_.longitudinal_cyclic = z(kTheta1s);
        m_.lateral_cyclic = z(kTheta1c);
        m_.tail_collective = z(kThetaT);
    }
    // Raw residuals (trim order).
    void raw_residuals(const Eigen::VectorXd& z, Eigen::VectorXd& f) {
        set_controls(z);
        state(z);
        m_.derivatives(0.0, x_, xdot_);
        if (samples_ > 0) {
            // Blade-passage mean: same states, psi1 over one passage.
            const double passage = 2.0 * std::numbers::pi / m_.configuration().main_rotor.blade_count;
            sum_.assign(xdot_.size(), 0.0);
            for (int k = 0; k < samples_; ++k) {
                x_[HelicopterModel::kRotorOffset] = fc_.psi1 + passage * k / samples_;
                m_.derivatives(0.0, x_, xdot_);
                for (std::size_t i = 0; i < sum_.size(); ++i) sum_[i] += xdot_[i] / samples_;
            }
            x_[HelicopterModel::kRotorOffset] = fc_.psi1;
            xdot_ = sum_;
        }
        f.resize(n());
        for (int i = 0; i < 6; ++i) f(i) = xdot_[static_cast<std::size_t>(i)];
        const double* rd = xdot_.data() + HelicopterModel::kRotorOffset;
        f(6) = rd[4], f(7) = rd[5], f(8) = rd[6];
        for (int i = 0; i < layout_.n_inflow; ++i) f(9 + i) = rd[7 + i];
        f(9 + layout_.n_inflow) = xdot_[m_.tail_inflow_index()];
    }
    std::vector<std::string> residual_names() const {
        std::vector<std::string> n{"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot",
                                   "beta0_ddot", "beta1s_ddot", "beta1c_ddot", "lambda0_dot"};
        if (layout_.n_inflow == 3) { n.emplace_back("lambda1s_dot"); n.emplace_back("lambda1c_dot"); }
        n.emplace_back("lambda_T_dot");
        return n;
    }
    std::vector<std::string> unknown_names() const {
        std::vector<std::string> n{"theta0", "theta1s", "theta1c", "theta_T", "roll", "pitch",
                                   "beta0", "beta1s", "beta1c", "lambda0"};
        if (layout_.n_inflow == 3) { n.emplace_back("lambda1s"); n.emplace_back("lambda1c"); }
        n.emplace_back("lambda_T");
        return n;
    }
    Eigen::VectorXd residual_scale() const {
        Eigen::VectorXd s = Eigen::VectorXd::Ones(n());
        for (int i = 6; i < 9; ++i) s(i) = omega_ * omega_;
        for (int i = 0; i < layout_.n_inflow; ++i) s(9 + i) = omega_;
        s(layout_.lambda_t()) = omega_t_;
        return s;
    }
    Eigen::VectorXd unknown_scale() const {
        Eigen::VectorXd s = Eigen::VectorXd::Constant(n(), 0.1);
        for (int i = 0; i < layout_.n_inflow; ++i) s(kLambda0 + i) = 0.01;
        s(layout_.lambda_t()) = 0.01;
        return s;
    }
    Eigen::VectorXd max_step(double angle) const {
        Eigen::VectorXd s = Eigen::VectorXd::Constant(n(), angle);
        for (int i = 0; i < layout_.n_inflow; ++i) s(kLambda0 + i) = 0.02;
        s(layout_.lambda_t()) = 0.02;
        return s;
    }
    std::vector<double>& xdot() { return xdot_; }

private:
    HelicopterModel& m_;
    FlightCondition fc_;
    std::size_t nr_ = 0;
    Layout layout_;
    std::vector<double> x_, xdot_, sum_;
    double omega_ = 1.0, omega_t_ = 1.0;
    int samples_ = 0;
};

std::string describe(const FlightCondition& fc) {
    std::ostringstream s;
    s.precision(4);
    s << "V = " << fc.speed << " m/s, gamma = " << fc.gamma / kDeg << " deg, chi = " << fc.chi / kDeg
      << " deg, h = " << fc.altitude << " m, psi1 = " << fc.psi1 / kDeg << " deg";
    if (fc.turn_rate != 0.0) s << ", turn rate = " << fc.turn_rate / kDeg << " deg/s";
    if (fc.inverted) s << ", inverted";
    return s.str();
}

}  // namespace

Eigen::Vector3d trim_body_velocity(double V, double g, double c, double phi, double theta) {
    const double cg = std::cos(g), sg = std::sin(g), cc = std::cos(c), sc = std::sin(c);
    const double cT = std::cos(theta), sT = std::sin(theta), cP = std::cos(phi), sP = std::sin(phi);
    return {V * (cT * cg * cc + sT * sg), V * (sP * (sT * cg * cc - cT * sg) + cP * cg * sc),
            V * (cP * (sT * cg * cc - cT * sg) - sP * cg * sc)};
}

TrimResult trim(HelicopterModel& m, const FlightCondition& fc, const TrimOptions& o) {
    Restore<int> contact(m.contact_mode);
    m.contact_mode = static_cast<int>(vehicle::ContactMode::none);
    TrimProblem prob(m, fc, o.revolution_average_samples);
    const int n = prob.n();
    const Layout& lay = prob.layout();

    Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    bool warm = o.initial && o.initial->unknowns.size() == n;
    if (warm) {
        z = o.initial->unknowns;
    } else {
        z(kTheta0) = o.guess_collective;
        z(kThetaT) = o.guess_tail_collective;
        z(kPitch) = o.guess_pitch;
        z(kRoll) = o.guess_roll;
        if (fc.inverted) {
            z(kRoll) = std::numbers::pi;
            z(kTheta0) = -o.guess_collective * 0.5;
        }
        z(kLambda0) = fc.inverted ? -0.05 : 0.05;
        z(lay.lambda_t()) = 0.05;
    }
    int evaluations = 0;
    const auto rscale = prob.residual_scale();
    const auto xscale = prob.unknown_scale();

    // Rotor (and tail-rotor inflow) pre-solve at the guessed controls and attitude: the rotor can
    // always be trimmed for given fuselage states and controls (thesis §5.3.2).
    {
        std::vector<int> idx;
        for (int i = kBeta0; i < n; ++i) idx.push_back(i);
        const int nk = static_cast<int>(idx.size());
        auto fr = [&](const Eigen::VectorXd& y, Eigen::VectorXd& f) {
            Eigen::VectorXd zz = z;
            for (int i = 0; i < nk; ++i) zz(idx[i]) = y(i);
            Eigen::VectorXd full;
            prob.raw_residuals(zz, full);
            f = full.tail(nk);
        };
        NewtonOptions ro;
        ro.tolerance = 1e-6;
        ro.max_iterations = 30;
        ro.unknown_scale = xscale.tail(nk);
        ro.residual_scale = rscale.tail(nk);
        ro.max_step = prob.max_step(o.max_angle_step).tail(nk);
        const auto rr = solve_newton(fr, z.tail(nk), ro);
        evaluations += rr.function_evaluations;
        if (rr.x.allFinite()) z.tail(nk) = rr.x;  // converged or not, the best rotor state found
    }

    auto f = [&](const Eigen::VectorXd& y, Eigen::VectorXd& r) { prob.raw_residuals(y, r); };
    NewtonOptions no;
    no.tolerance = o.tolerance;
    no.max_iterations = o.max_iterations;
    no.unknown_scale = xscale;
    no.residual_scale = rscale;
    no.max_step = prob.max_step(o.max_angle_step);
    no.perturbation = 1e-6 * xscale;
    no.residual_names = prob.residual_names();
    no.unknown_names = prob.unknown_names();
    const NewtonResult nr = solve_newton(f, z, no);
    evaluations += nr.function_evaluations;

    TrimResult res;
    res.converged = nr.converged;
    res.iterations = nr.iterations;
    res.evaluations = evaluations;
    res.condition = fc;
    res.unknowns = nr.x;
    res.history = nr.history;
    res.jacobian_condition = nr.jacobian_condition;
    res.residual_names = prob.residual_names();
    res.residuals.assign(nr.residual.data(), nr.residual.data() + nr.residual.size());
    res.max_weighted_residual = nr.weighted_max;
    res.worst_residual = nr.worst_residual >= 0 ? res.residual_names[static_cast<std::size_t>(nr.worst_residual)] : "";
    // Final state and derivatives at the solution (also leaves the controls set).
    Eigen::VectorXd fin;
    prob.raw_residuals(nr.x, fin);
    res.state = prob.state(nr.x);
    res.derivatives = prob.xdot();
    res.collective = nr.x(kTheta0);
    res.longitudinal_cyclic = nr.x(kTheta1s);
    res.lateral_cyclic = nr.x(kTheta1c);
    res.tail_collective = nr.x(kThetaT);
    res.roll = nr.x(kRoll);
    res.pitch = nr.x(kPitch);
    res.u = res.state[0], res.v = res.state[1], res.w = res.state[2];
    res.p = res.state[3], res.q = res.state[4], res.r = res.state[5];
    {
        std::vector<double> xd(res.state.size());
        const auto ev = m.evaluate(res.state, xd);
        res.main_rotor_power = ev.main_rotor.power;
        res.lambda0 = ev.main_rotor.lambda0;
        res.lambda1s = ev.main_rotor.lambda1s;
        res.lambda1c = ev.main_rotor.lambda1c;
        res.tail_mu_n = ev.tail_rotor.mu_n;
        res.tail_rotor_vortex_ring = ev.tail_rotor.vortex_ring;
    }
    const std::size_t ro = HelicopterModel::kRotorOffset;
    res.beta0 = res.state[ro + 1], res.beta1s = res.state[ro + 2], res.beta1c = res.state[ro + 3];
    res.lambda_tail = res.state[m.tail_inflow_index()];
    res.tail_rotor_lower_branch = res.tail_mu_n > 0.0 && res.lambda_tail < res.tail_mu_n;

    std::ostringstream s;
    if (nr.converged) {
        s << "trim converged at " << describe(fc) << " in " << nr.iterations << " iterations; " << nr.message;
        if (o.revolution_average_samples > 0)
            s << " (blade-passage mean of " << o.revolution_average_samples << " azimuths)";
        if (res.tail_rotor_vortex_ring)
            s << "; WARNING: tail rotor in the vortex-ring region (" << (res.tail_rotor_lower_branch ? "lower" : "normal")
              << " branch, mu_n = " << res.tail_mu_n << ", lambda_T = " << res.lambda_tail
              << "): the trim is not unique (spec §6.2)";
    } else {
        s << "trim failed at " << describe(fc) << ": " << nr.message;
        if (nr.jacobian_condition > 1e8)
            s << " (ill-conditioned: near a fold of the trim, e.g. the tail-rotor vortex-ring fold of spec §6.2, or "
                 "beyond the flight envelope)";
        if (!warm) s << "; cold start (no continuation from a neighbouring trim)";
    }
    res.message = s.str();
    if (!nr.converged && o.throw_on_failure) throw TrimError(res.message, res);
    return res;
}

void apply_trim(HelicopterModel& m, const TrimResult& r) {
    m.collective = r.collective;
    m.longitudinal_cyclic = r.longitudinal_cyclic;
    m.lateral_cyclic = r.lateral_cyclic;
    m.tail_collective = r.tail_collective;
    m.initial_u = r.u, m.initial_v = r.v, m.initial_w = r.w;
    m.initial_p = r.p, m.initial_q = r.q, m.initial_r = r.r;
    m.initial_roll = r.roll, m.initial_pitch = r.pitch, m.initial_heading = r.condition.heading;
    m.initial_altitude = r.condition.altitude;
}

std::vector<TrimResult> trim_sweep(HelicopterModel& m, const std::vector<FlightCondition>& points, TrimOptions o,
                                   const std::function<void(std::size_t, std::size_t, const TrimResult&)>& progress) {
    std::vector<TrimResult> out;
    out.reserve(points.size());
    o.throw_on_failure = false;
    const TrimResult* last = nullptr;
    TrimResult last_good;
    for (std::size_t i = 0; i < points.size(); ++i) {
        TrimOptions oi = o;
        oi.initial = last;
        TrimResult r = trim(m, points[i], oi);
        if (!r.converged && last) {
            // (a) sub-step from the last converged point (continuation with a smaller step).
            const FlightCondition a = last->condition, b = points[i];
            TrimResult cur = *last;
            bool ok = true;
            const int sub = 4;
            for (int k = 1; k <= sub && ok; ++k) {
                const double t = static_cast<double>(k) / sub;
                FlightCondition c = b;
                c.speed = a.speed + t * (b.speed - a.speed);
                c.gamma = a.gamma + t * (b.gamma - a.gamma);
                c.chi = a.chi + t * (b.chi - a.chi);
                c.altitude = a.altitude + t * (b.altitude - a.altitude);
                c.psi1 = a.psi1 + t * (b.psi1 - a.psi1);
                c.turn_rate = a.turn_rate + t * (b.turn_rate - a.turn_rate);
                TrimOptions os = o;
                os.initial = &cur;
                TrimResult rs = trim(m, c, os);
                ok = rs.converged;
                if (ok) cur = rs;
            }
            if (ok) {
                cur.note = "converged by sub-stepping from the previous point";
                r = cur;
            }
        }
        if (!r.converged && last) {
            // (b) the tail rotor on another branch: restart theta_T (and lambda_T) from offsets.
            for (double off : {-8.0, -16.0, 8.0}) {
                TrimResult seed = *last;
                seed.unknowns(kThetaT) += off * kDeg;
                seed.unknowns(seed.unknowns.size() - 1) = std::max(0.0, seed.tail_mu_n) + (off < 0 ? -0.005 : 0.01);
                TrimOptions os = o;
                os.initial = &seed;
                TrimResult rs = trim(m, points[i], os);
                if (rs.converged) {
                    std::ostringstream s;
                    s << "continuation from the previous point failed; converged after restarting the tail "
                         "collective "
                      << off << " deg away, on the " << (rs.tail_rotor_lower_branch ? "lower" : "normal")
                      << " tail-rotor branch";
                    rs.note = s.str();
                    r = rs;
                    break;
                }
            }
        }
        if (r.converged && last && last->tail_rotor_lower_branch != r.tail_rotor_lower_branch) {
            r.note += (r.note.empty() ? "" : "; ");
            r.note += std::string("tail-rotor branch changed: ") + (last->tail_rotor_lower_branch ? "lower" : "normal") +
                      " -> " + (r.tail_rotor_lower_branch ? "lower" : "normal") +
                      " (the normal branch folded between the two speeds, spec §6.2)";
        }
        if (!r.converged && !last) {
            // A failed first point: a cold start is all there is; report as is.
        }
        out.push_back(r);
        if (r.converged) {
            last_good = r;
            last = &last_good;
        }
        if (progress) progress(i, points.size(), out.back());
    }
    return out;
}

}  // namespace rotorsim::analysis
