// Linearisation and modes of the helicopter against the nonlinear model and the thesis
// (digest §11.3-11.5; spec §10.2), and the trimmed start of a time simulation.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/rotorcraft_linearise.hpp"
#include "analysis/rotorcraft_trim.hpp"
#include "math/quaternion.hpp"
#include "ode/rk4.hpp"
#include "test_angles.hpp"

using namespace rotorsim;

namespace {

using rotorsim::test::kDegPerRad;

const analysis::Mode* find_mode(const std::vector<analysis::Mode>& modes, const std::string& name) {
    for (const auto& m : modes)
        if (m.name == name) return &m;
    return nullptr;
}

std::vector<analysis::Mode> hover_modes(int inflow) {
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("puma"));
    m.parameter("main_rotor.inflow_model").integer = inflow;
    m.initialize(0);
    const auto t = analysis::trim(m, analysis::FlightCondition{});
    const auto lin = analysis::linearise_rotorcraft(m, t);
    const auto eight = analysis::without_heading(lin.steady);
    return analysis::modal_analysis(eight.A, eight.state_names);
}

// Padfield rigid-body coordinates (u w q theta v p phi r) of a full helicopter state.
Eigen::Matrix<double, 8, 1> padfield_state(const std::vector<double>& x) {
    const auto e = math::euler_from_quaternion(math::Quaternion(x[6], x[7], x[8], x[9]));
    Eigen::Matrix<double, 8, 1> s;
    s << x[0], x[2], x[4], e.theta, x[1], x[3], e.phi, x[5];
    return s;
}

}  // namespace

TEST(PumaModes, hover_has_the_unstable_phugoid_type_oscillation_twice_as_unstable_with_nonuniform_inflow) {
    // Thesis Table 6.5 (coupled, steady rotor, Puma hover): +0.37 +- 0.51i nonuniform,
    // +0.125 +- 0.334i uniform; "the phugoid becomes almost twice as unstable in hover".
    // Spec §10.2 (P): one unstable pair with either inflow, growth ratio 1.9.
    const auto non = hover_modes(0), uni = hover_modes(1);
    const auto* pn = find_mode(non, "phugoid");
    const auto* pu = find_mode(uni, "phugoid");
    ASSERT_NE(pn, nullptr);
    ASSERT_NE(pu, nullptr);
    EXPECT_GT(pn->eigenvalue.real(), 0.0);
    EXPECT_GT(pu->eigenvalue.real(), 0.0);
    EXPECT_TRUE(pn->oscillatory && pu->oscillatory);
    const double ratio = pn->eigenvalue.real() / pu->eigenvalue.real();
    EXPECT_GT(ratio, 1.5);
    EXPECT_LT(ratio, 2.5);
    // Frequencies: the thesis's own Puma data set differs from Padfield's (spec §10.2 reports 1-12 %
    // frequency differences for the constrained pairs); 20 % stated here.
    EXPECT_NEAR(pn->eigenvalue.imag(), 0.51, 0.2 * 0.51);
    EXPECT_NEAR(pu->eigenvalue.imag(), 0.334, 0.2 * 0.334);
    // Exactly one unstable oscillation with nonuniform inflow (spec (P)).
    int unstable_osc = 0;
    for (const auto& m : non) unstable_osc += m.oscillatory && m.eigenvalue.real() > 1e-6;
    EXPECT_EQ(unstable_osc, 1);
    RecordProperty("nonuniform_phugoid", std::to_string(pn->eigenvalue.real()) + " +- " + std::to_string(pn->eigenvalue.imag()) + "i");
    RecordProperty("uniform_phugoid", std::to_string(pu->eigenvalue.real()) + " +- " + std::to_string(pu->eigenvalue.imag()) + "i");
}

TEST(PumaModes, forward_flight_at_60_mps_is_stable_with_a_short_period_and_a_dutch_roll) {
    // Thesis Tables 6.5/6.6/6.9, 60 m/s: phugoid -0.02 +- 0.12i, Dutch roll -0.93 +- 3.15i,
    // short period -0.78 +- 1.70i (nonuniform). Checked: all named, all stable.
    vehicle::RotorcraftModel m(vehicle::builtin_configuration("puma"));
    analysis::FlightCondition f;
    f.speed = 60;
    const auto t = analysis::trim(m, f);
    const auto eight = analysis::without_heading(analysis::linearise_rotorcraft(m, t).steady);
    const auto modes = analysis::modal_analysis(eight.A, eight.state_names);
    for (const char* n : {"phugoid", "short period", "Dutch roll", "roll subsidence", "spiral"}) {
        const auto* md = find_mode(modes, n);
        ASSERT_NE(md, nullptr) << n;
        EXPECT_LT(md->eigenvalue.real(), 0.0) << n;
    }
    EXPECT_NEAR(find_mode(modes, "phugoid")->eigenvalue.imag(), 0.12, 0.05);
    EXPECT_NEAR(find_mode(modes, "short period")->eigenvalue.real(), -0.78, 0.2);
}

namespace {
// Doublet responses of the Puma at 40 m/s (thesis §6.4.4 condition, one control at a time): a
// doublet of amplitude `amp` and 1 s (+amp for 0.5 s, -amp for 0.5 s). Nonlinear: the model
// integrated from the trim with its own fixed azimuth step (RK4). Linear: the unsteady-rotor model
// (all rotor states), integrated with RK4 at the same step. Trim and linear model of the
// blade-passage mean (8 azimuths), the motion the nonlinear model follows on average.
class PumaDoublets {
public:
    using Response = std::vector<Eigen::Matrix<double, 8, 1>>;  // Padfield u w q theta v p phi r
    PumaDoublets() {
        analysis::FlightCondition f;
        f.speed = 40;
        analysis::TrimOptions to;
        to.revolution_average_samples = 8;
        t_ = analysis::trim(m_, f, to);
        analysis::LinearisationOptions lo;
        lo.revolution_average_samples = 8;
        lin_ = analysis::linearise_rotorcraft(m_, t_, lo);
        m_.contact_mode = static_cast<int>(vehicle::ContactMode::none);
        h_ = m_.fixed_step();
        steps_ = static_cast<int>(std::ceil(2.0 / h_));
    }
    // The nonlinear response over 2 s (amp = 0: the free response from the trim, its N_b/rev ripple).
    Response nonlinear(int control, double amp) {
        const char* const names[4] = {"collective", "longitudinal_cyclic", "lateral_cyclic", "tail_collective"};
        double* inputs[4];
        double trim_u[4];
        for (int k = 0; k < 4; ++k) inputs[k] = &m_.control(names[k]), trim_u[k] = t_.control(names[k]);
        Response out;
        std::vector<double> x = t_.state;
        ode::Rk4Integrator rk(x.size(), [&](double tt, std::span<const double> xx, std::span<double> dd) {
            for (int k = 0; k < 4; ++k) *inputs[k] = trim_u[k];
            *inputs[control] += doublet(tt, amp);
            m_.derivatives(tt, xx, dd);
        }, h_);
        out.push_back(padfield_state(x));
        for (int i = 0; i < steps_; ++i) {
            rk.integrate(i * h_, (i + 1) * h_, x);
            m_.end_of_step(i * h_, (i + 1) * h_, x);
            out.push_back(padfield_state(x));
        }
        return out;
    }
    // The linear response (perturbation from the trim) over 2 s, at the same instants.
    Response linear(int control, double amp) const {
        const Eigen::MatrixXd& A = lin_.unsteady.A;
        const Eigen::MatrixXd& B = lin_.unsteady.B;
        Eigen::VectorXd dx = Eigen::VectorXd::Zero(A.rows());
        auto rhs = [&](double tt, const Eigen::VectorXd& y) {
            Eigen::VectorXd du = Eigen::VectorXd::Zero(4);
            du(control) = doublet(tt, amp);
            return Eigen::VectorXd(A * y + B * du);
        };
        Response out{Eigen::Matrix<double, 8, 1>::Zero()};
        for (int i = 0; i < steps_; ++i) {
            const double tt = i * h_;
            const Eigen::VectorXd k1 = rhs(tt, dx), k2 = rhs(tt + h_ / 2, dx + h_ / 2 * k1),
                                  k3 = rhs(tt + h_ / 2, dx + h_ / 2 * k2), k4 = rhs(tt + h_, dx + h_ * k3);
            dx += h_ / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            out.push_back(dx.head<8>());  // Padfield order shared (psi is index 8)
        }
        return out;
    }

private:
    static double doublet(double time, double amp) { return time < 0.5 ? amp : time < 1.0 ? -amp : 0.0; }
    vehicle::RotorcraftModel m_{vehicle::builtin_configuration("puma")};
    analysis::TrimResult t_;
    analysis::RotorcraftLinearisation lin_;
    double h_ = 0;
    int steps_ = 0;
};

const char* const kPadfieldNames[8] = {"u", "w", "q", "theta", "v", "p", "phi", "r"};

// Peak of `nl` (a perturbation response) and the largest |nl - lin| of variable k over 2 s.
struct Agreement {
    double peak = 0, difference = 0;
    // Stated tolerance: 10 % of the variable's peak response over 2 s, plus 2e-3 m/s or rad/s or rad
    // (the linearisation is of the blade-passage mean, the nonlinear rotor is periodic).
    double tolerance() const { return 0.1 * peak + 2e-3; }
};
Agreement agreement(const PumaDoublets::Response& nl, const PumaDoublets::Response& lin, int k) {
    Agreement a;
    for (std::size_t i = 0; i < nl.size(); ++i) {
        a.peak = std::max(a.peak, std::abs(nl[i](k)));
        a.difference = std::max(a.difference, std::abs(nl[i](k) - lin[i](k)));
    }
    return a;
}
// forced - free, and the odd part (forced(+a) - forced(-a)) / 2, of two nonlinear responses.
PumaDoublets::Response minus(const PumaDoublets::Response& a, const PumaDoublets::Response& b, double scale = 1.0) {
    PumaDoublets::Response d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) d[i] = scale * (a[i] - b[i]);
    return d;
}
}  // namespace

// The amplitude. The linear-nonlinear difference is quadratic in the doublet amplitude, measured
// (max |difference| in u over 2 s, against the peak u response; same rig):
//              0.125 deg         0.25 deg          0.5 deg           1 deg
//   collective 0.00064 / 0.0120  0.00266 / 0.0254  0.0108 / 0.0562   0.0442 / 0.135   (5, 10, 19, 33 %)
//   tail coll. 0.00026 / 0.0005  0.00103 / 0.0009  0.0041 / 0.0037   0.0163 / 0.0155
// i.e. x4 per doubling of the amplitude (relative error growing linearly with it): at 0.5 deg the
// collective and tail-collective u responses failed the tolerance, from their second-order part.
// It is the even part of the response (identical for +amp and -amp doublets): for the collective,
// at 2 s, -0.0082 m/s from the pitch attitude's even part (-g theta; 0.0008 rad, from the pitching
// moment's quadratic part) and -0.0025 m/s from the main rotor's X force; for the tail collective
// the kinematic r v term (yaw rate times sideslip velocity, both odd, their product even) -0.0031
// m/s. The odd part of the nonlinear response agrees with the linear model to 0.1-0.5 % of peak for
// every control and variable (test below), and the linear derivatives vary by < 1 % (X_theta0,
// M_theta0) to ~3 % (X_w, X_q) over one blade passage of psi1: not a model or time-periodicity error.
// So the comparison is at 0.25 deg, where the linear model is valid for all eight variables
// (collective u: 0.59 of the tolerance, 10.5 % of its peak; all others <= 0.26 of it).
TEST(PumaLinearisation, linear_and_nonlinear_responses_to_a_small_doublet_agree_over_2_s) {
    PumaDoublets rig;
    const double amp = 0.25 / kDegPerRad;
    const auto free = rig.nonlinear(0, 0.0);
    for (int control = 0; control < 4; ++control) {
        const auto nl = minus(rig.nonlinear(control, amp), free);
        const auto lin = rig.linear(control, amp);
        for (int k = 0; k < 8; ++k) {
            const auto a = agreement(nl, lin, k);
            EXPECT_LT(a.difference, a.tolerance()) << "control " << control << ", " << kPadfieldNames[k] << ": peak "
                                                   << a.peak << ", max linear-nonlinear difference " << a.difference;
        }
    }
}

TEST(PumaLinearisation, at_0_5_deg_the_difference_is_the_quadratic_part_and_the_odd_part_agrees) {
    // The evidence above as a check: at 0.5 deg the odd part (forced(+a) - forced(-a)) / 2 of the
    // nonlinear response, which holds no even-order (quadratic) term, agrees with the linear model
    // within the stated tolerance for every control and variable (measured: <= 0.16 of it), and the
    // u difference of the plain response grows x4 from 0.25 to 0.5 deg for the collective (measured
    // 4.08) and the tail collective (3.97).
    PumaDoublets rig;
    const double amp = 0.5 / kDegPerRad;
    const auto free = rig.nonlinear(0, 0.0);
    for (int control = 0; control < 4; ++control) {
        const auto plus = rig.nonlinear(control, amp);
        const auto odd = minus(plus, rig.nonlinear(control, -amp), 0.5);
        const auto lin = rig.linear(control, amp);
        for (int k = 0; k < 8; ++k) {
            const auto a = agreement(odd, lin, k);
            EXPECT_LT(a.difference, a.tolerance()) << "control " << control << ", odd part of " << kPadfieldNames[k]
                                                   << ": peak " << a.peak << ", max difference " << a.difference;
        }
        if (control == 0 || control == 3) {
            const double at_half = agreement(minus(plus, free), lin, 0).difference;
            const double at_quarter =
                agreement(minus(rig.nonlinear(control, amp / 2), free), rig.linear(control, amp / 2), 0).difference;
            const double ratio = at_half / at_quarter;
            EXPECT_GT(ratio, 3.5) << "control " << control;
            EXPECT_LT(ratio, 4.5) << "control " << control;
            RecordProperty("u_difference_ratio_0.5_to_0.25_deg_control_" + std::to_string(control), std::to_string(ratio));
        }
    }
}

TEST(PumaTrimmedStart, five_seconds_with_the_trimmed_controls_held_stay_within_0_2_of_trim) {
    // Issue 4: a 5 s run with the trimmed controls held stays within 0.2 m/s and 0.2 deg of trim.
    // The trim of the blade-passage mean (8 azimuths): at fixed psi1 the instantaneous derivatives
    // are zero but the mean is not, and the Puma drifts ~2 deg in roll in 5 s at 40 m/s.
    for (double speed : {0.0, 40.0}) {
        vehicle::RotorcraftModel m(vehicle::builtin_configuration("puma"));
        analysis::FlightCondition f;
        f.speed = speed;
        f.altitude = 500;
        analysis::TrimOptions to;
        to.revolution_average_samples = 8;
        const auto t = analysis::trim(m, f, to);
        // Zero (blade-passage mean) derivatives for every state that is not a kinematic integral
        // (position, azimuth): the trim is of all states.
        for (std::size_t i = 0; i < t.derivatives.size(); ++i) {
            if (i >= 10 && i <= 13) continue;  // x_E, y_E, z_E, psi1
            EXPECT_LT(std::abs(t.derivatives[i]), 1e-7) << m.state_names()[i];
        }
        std::vector<double> x = t.state;
        const double h = m.fixed_step();
        ode::Rk4Integrator rk(x.size(), [&](double tt, std::span<const double> xx, std::span<double> dd) {
            m.derivatives(tt, xx, dd);
        }, h);
        const auto s0 = padfield_state(x);
        double dv = 0, da = 0;
        const int steps = static_cast<int>(std::ceil(5.0 / h));
        for (int i = 0; i < steps; ++i) {
            rk.integrate(i * h, (i + 1) * h, x);
            m.end_of_step(i * h, (i + 1) * h, x);
            const auto s = padfield_state(x);
            for (int k : {0, 1, 4}) dv = std::max(dv, std::abs(s(k) - s0(k)));
            for (int k : {3, 6}) da = std::max(da, std::abs(s(k) - s0(k)) * kDegPerRad);
        }
        EXPECT_LT(dv, 0.2) << "V = " << speed;
        EXPECT_LT(da, 0.2) << "V = " << speed;
        RecordProperty("max_velocity_deviation_V" + std::to_string(int(speed)), std::to_string(dv));
        RecordProperty("max_attitude_deviation_deg_V" + std::to_string(int(speed)), std::to_string(da));
    }
}
