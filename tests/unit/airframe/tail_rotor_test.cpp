// Tests of the actuator-disc tail rotor (src/airframe/tail_rotor.hpp), helicopter-model-spec.md §6
// and its §6.4 oracles. Parameters: spec §11 (Padfield App. 4B as re-used), cg at O so positions
// are the cg arms d_T.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "airframe/tail_rotor.hpp"
#include "model/model.hpp"
#include "vehicle/rigid_body.hpp"
#include "test_angles.hpp"

using namespace rotorsim;
using airframe::TailRotor;
using airframe::TailRotorInflowModel;
using airframe::TailRotorParameters;
using vehicle::AirframeState;
using vehicle::Vec3;

namespace {
using rotorsim::test::kDeg;

TailRotorParameters bo105() {  // s = +1
    TailRotorParameters p;
    p.radius = 0.95;
    p.rotor_speed = 233.1;
    p.blade_count = 2;
    p.chord = 0.18;
    p.lift_slope = 5.7;
    p.position = Vec3(-6.080, 0.0, -1.72);
    p.thrust_direction = Vec3(0.0, 1.0, 0.0);
    p.blockage_factor = airframe::fin_blockage_factor(0.805, 0.95);
    return p;
}
TailRotorParameters puma() {  // s = -1
    TailRotorParameters p;
    p.radius = 1.56;
    p.rotor_speed = 130.1;
    p.blade_count = 5;
    p.chord = 0.186;
    p.lift_slope = 5.73;
    p.position = Vec3(-9.0375, 0.0, -1.587);
    p.thrust_direction = Vec3(0.0, -1.0, 0.0);
    p.blockage_factor = airframe::fin_blockage_factor(1.395, 1.56);
    return p;
}

// Collective giving steady-state thrust T (bisection through the model's own steady_inflow).
double collective_for_thrust(const TailRotor& tr, const AirframeState& s, double thrust) {
    double lo = -0.5, hi = 0.8;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double t = tr.evaluate(s, mid, tr.steady_inflow(s, mid)).thrust;
        (t < thrust ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

TEST(TailRotor, fin_blockage_default_matches_choice17_values) {
    // CHOICE 17: f_fb = 1 - 3/4 S_fn/(pi R_T^2): 0.863 (Puma), 0.787 (Bo105), printed to 3 digits.
    EXPECT_NEAR(airframe::fin_blockage_factor(1.395, 1.56), 0.863, 5e-4);
    EXPECT_NEAR(airframe::fin_blockage_factor(0.805, 0.95), 0.787, 5e-4);
}

TEST(TailRotor, bo105_hover_thrust_1073N_gives_spec_ct_inflow_and_time_constant) {
    // §6.4 hover (P), Bo105 2096 kg: T_T = 1073 N <-> C_T,be = 0.00800, lambda_T = 0.0633,
    // tau = 0.849/(4 lambda Omega_T) = 0.0144 s. Tolerances: half a unit of the printed digit.
    const TailRotor tr(bo105());
    const AirframeState hover;
    const double th = collective_for_thrust(tr, hover, 1073.0);
    const double lam = tr.steady_inflow(hover, th);
    const auto o = tr.evaluate(hover, th, lam);
    EXPECT_NEAR(o.thrust, 1073.0, 1e-6);
    EXPECT_NEAR(o.ct_blade_element, 0.00800, 5e-6);
    EXPECT_NEAR(lam, 0.0633, 5e-5);
    EXPECT_NEAR(tr.parameters().apparent_mass / (4.0 * lam * 233.1), 0.0144, 5e-5);
    // The prototype's whole-aircraft trim carries this thrust at theta_T = 9.44 deg (§6.4).
    EXPECT_NEAR(th / kDeg, 9.44, 5e-3);
    std::printf("[ measured ] Bo105 hover: C_T,be %.6f lambda_T %.6f theta_T %.4f deg\n", o.ct_blade_element, lam, th / kDeg);
}

TEST(TailRotor, puma_hover_thrust_3447N_gives_spec_ct_inflow_and_time_constant) {
    // §6.4 hover (P), Puma: T_T = 3447 N <-> C_T,be = 0.01035, lambda_T = 0.0719, tau = 0.0227 s.
    const TailRotor tr(puma());
    const AirframeState hover;
    const double th = collective_for_thrust(tr, hover, 3447.0);
    const double lam = tr.steady_inflow(hover, th);
    const auto o = tr.evaluate(hover, th, lam);
    EXPECT_NEAR(o.ct_blade_element, 0.01035, 5e-6);
    EXPECT_NEAR(lam, 0.0719, 5e-5);
    EXPECT_NEAR(tr.parameters().apparent_mass / (4.0 * lam * 130.1), 0.0227, 5e-5);
    EXPECT_NEAR(o.thrust, 3447.0, 1e-6);
    // The prototype's whole-aircraft trim carries this thrust at theta_T = 9.46 deg (§6.4).
    EXPECT_NEAR(th / kDeg, 9.46, 5e-3);
    EXPECT_GT(-o.loads.force.y(), 0.0);  // Puma pushes the tail to port
}

TEST(TailRotor, hover_torque_balance_collective_matches_closed_form) {
    // §6.4 closed form (MT): T_T = Q/|x_T|, theta_T = 6 C_T,be/(a sigma) + 1.5 lambda_T:
    // Bo105 Q 6603 N m -> 1086 N, sigma_T 0.1206, 9.52 deg; Puma Q 31355 N m -> 3469 N,
    // sigma_T 0.1898, 9.50 deg. Tolerances: half a unit in the last printed digit.
    const AirframeState hover;
    struct Case { TailRotorParameters p; double q, t, sigma, theta_deg; };
    for (const Case& c : {Case{bo105(), 6603.0, 1086.0, 0.1206, 9.52}, Case{puma(), 31355.0, 3469.0, 0.1898, 9.50}}) {
        const TailRotor tr(c.p);
        const double thrust = c.q / std::abs(c.p.position.x());
        EXPECT_NEAR(thrust, c.t, 0.5);
        EXPECT_NEAR(c.p.solidity(), c.sigma, 5e-5);
        const double th = collective_for_thrust(tr, hover, thrust);
        EXPECT_NEAR(th / kDeg, c.theta_deg, 5e-3);
        // and the yawing moment balances the main-rotor torque Q (sign: opposes the rotor's reaction)
        const auto o = tr.evaluate(hover, th, tr.steady_inflow(hover, th));
        EXPECT_NEAR(std::abs(o.loads.moment.z()), c.q, 1e-6 * c.q);
        std::printf("[ measured ] theta_T for T = Q/|x_T| = %.1f N: %.4f deg\n", thrust, th / kDeg);
    }
}

TEST(TailRotor, hover_induced_velocity_matches_momentum_theory) {
    // Momentum theory: v_i = sqrt(T_disc/(2 rho A)) with T_disc the disc's own thrust (before the
    // fin blockage f_fb). Checked with and without blockage, at sea level and 3000 m density;
    // 1e-10 relative: the steady root is solved to 1e-15 in lambda.
    for (double ffb : {1.0, airframe::fin_blockage_factor(0.805, 0.95)}) {
        for (double rho : {1.225, 0.9091}) {
            auto p = bo105();
            p.blockage_factor = ffb;
            const TailRotor tr(p);
            AirframeState s;
            s.density = rho;
            const double th = 8.0 * kDeg;
            const double lam = tr.steady_inflow(s, th);
            const auto o = tr.evaluate(s, th, lam);
            const double t_disc = o.thrust / ffb;
            EXPECT_NEAR(lam * p.tip_speed(), std::sqrt(t_disc / (2.0 * rho * p.disc_area())), 1e-10 * lam * p.tip_speed());
        }
    }
}

TEST(TailRotor, steady_state_balances_blade_element_and_glauert_thrust) {
    // §6.4 signs: in steady state C_T,be = C_T,Gl and lambda_T_dot = 0; at forward speed and in
    // climb/descent too.
    const TailRotor tr(puma());
    for (const Vec3& v : {Vec3(0, 0, 0), Vec3(40, 0, 0), Vec3(0, 5, 0), Vec3(30, -8, 3)}) {
        AirframeState s;
        s.velocity_air = v;
        const double lam = tr.steady_inflow(s, 10.0 * kDeg);
        const auto o = tr.evaluate(s, 10.0 * kDeg, lam);
        EXPECT_NEAR(o.ct_blade_element, o.ct_glauert, 1e-13);
        EXPECT_NEAR(o.inflow_derivative, 0.0, 1e-9);
    }
}

TEST(TailRotor, thrust_rises_with_collective_and_with_hub_motion_along_its_induced_flow) {
    // §6.4 signs: dT/dtheta_T > 0 (steady); at fixed lambda_T a hub moving along -n_T (mu_n > 0)
    // raises the thrust, moving along +n_T lowers it.
    const TailRotor tr(bo105());
    const AirframeState hover;
    const double t1 = tr.evaluate(hover, 8 * kDeg, tr.steady_inflow(hover, 8 * kDeg)).thrust;
    const double t2 = tr.evaluate(hover, 9 * kDeg, tr.steady_inflow(hover, 9 * kDeg)).thrust;
    EXPECT_GT(t2, t1);
    AirframeState along_flow, against_flow;
    along_flow.velocity_air = Vec3(0, -3.0, 0);   // Bo105 n_T = +y: moving to port is along -n_T
    against_flow.velocity_air = Vec3(0, 3.0, 0);
    const auto a = tr.evaluate(along_flow, 8 * kDeg, 0.06), h = tr.evaluate(hover, 8 * kDeg, 0.06),
               b = tr.evaluate(against_flow, 8 * kDeg, 0.06);
    EXPECT_GT(a.mu_n, 0.0);
    EXPECT_GT(a.thrust, h.thrust);
    EXPECT_LT(b.thrust, h.thrust);
}

TEST(TailRotor, inflow_time_constants_of_the_three_models) {
    // CHOICE 16, Bo105 hover near lambda = 0.063 (G = 4 lambda). d(lambda_dot)/d(lambda) at the
    // steady state, by central difference (step 1e-6: truncation ~1e-10 relative):
    //   pitt_peters:    -Omega_T (4 lambda + a sigma/4)/M  (momentum part: tau = M/(4 lambda Omega))
    //   prescribed_tau: -(1 + a sigma/(4 G))/tau_T        (momentum part exactly 1/tau_T)
    //   helix_literal:  -(4 lambda + a sigma/4)/tau_T      (thesis: real tau ~ 0.03-0.04 s for 0.014 s)
    const double th = 9.0 * kDeg, tau = 0.014;
    for (auto model : {TailRotorInflowModel::pitt_peters, TailRotorInflowModel::prescribed_tau, TailRotorInflowModel::helix_literal}) {
        auto p = bo105();
        p.inflow_model = model;
        p.time_constant = tau;
        const TailRotor tr(p);
        const AirframeState hover;
        const double lam = tr.steady_inflow(hover, th);
        const double d = 1e-6;
        const double slope = (tr.evaluate(hover, th, lam + d).inflow_derivative - tr.evaluate(hover, th, lam - d).inflow_derivative) / (2 * d);
        const double as4 = p.lift_slope * p.solidity() / 4.0, g = 4.0 * lam;
        double expected = 0.0;
        if (model == TailRotorInflowModel::pitt_peters) expected = -p.rotor_speed * (g + as4) / p.apparent_mass;
        if (model == TailRotorInflowModel::prescribed_tau) expected = -(1.0 + as4 / g) / tau;
        if (model == TailRotorInflowModel::helix_literal) expected = -(g + as4) / tau;
        EXPECT_NEAR(slope / expected, 1.0, 1e-6);
        if (model == TailRotorInflowModel::helix_literal) {
            EXPECT_GT(-1.0 / slope, 0.03);  // corrections B6: the literal form is 2-3x slower than tau_T
            EXPECT_LT(-1.0 / slope, 0.04);
        }
    }
}

TEST(TailRotor, puma_hover_thrust_sensitivity_along_steady_inflow_is_0p093) {
    // §6.2: dC_T/dtheta_T = (a sigma/2)(1/3 + mu^2/2) G/(G + a sigma/4); Puma hover: 0.093 (the spec
    // attaches 0.093 to G, but G = 4 lambda = 0.288 there; 0.093 is dC_T/dtheta_T). Finite
    // difference of the steady solution, step 1e-5 rad.
    const TailRotor tr(puma());
    const AirframeState hover;
    const double th = collective_for_thrust(tr, hover, 3447.0), d = 1e-5;
    const double c1 = tr.evaluate(hover, th + d, tr.steady_inflow(hover, th + d)).ct_blade_element;
    const double c0 = tr.evaluate(hover, th - d, tr.steady_inflow(hover, th - d)).ct_blade_element;
    const double lam = tr.steady_inflow(hover, th);
    const double as = 5.73 * puma().solidity(), g = 4.0 * lam;
    const double closed = 0.5 * as / 3.0 * g / (g + as / 4.0);
    EXPECT_NEAR((c1 - c0) / (2 * d), closed, 1e-7);
    EXPECT_NEAR(closed, 0.093, 5e-4);
}

TEST(TailRotor, more_collective_gives_padfield_response_signs_for_both_rotation_senses) {
    // §6.4 and §1.7: Puma more theta_T -> v_dot < 0, p_dot < 0, r_dot > 0; Bo105 the mirror image.
    struct Case { TailRotorParameters p; vehicle::MassProperties m; double sign; };
    for (const Case& c : {Case{puma(), {5805, 9638, 33240, 25889, 2226}, -1.0}, Case{bo105(), {2200, 1433, 4973, 4099, 660}, 1.0}}) {
        const TailRotor tr(c.p);
        const vehicle::RigidBody body(c.m);
        const AirframeState hover;
        const double th = 9 * kDeg, dth = 1 * kDeg;
        auto loads = [&](double t) { return tr.evaluate(hover, t, tr.steady_inflow(hover, t)).loads; };
        const auto l1 = loads(th + dth), l0 = loads(th);
        const Vec3 dv = (l1.force - l0.force) / c.m.mass;
        const Vec3 dw = body.angular_acceleration(Vec3::Zero(), l1.moment - l0.moment);
        EXPECT_GT(c.sign * dv.y(), 0.0);
        EXPECT_GT(c.sign * dw.x(), 0.0);
        EXPECT_LT(c.sign * dw.z(), 0.0);
    }
}

TEST(TailRotor, mirrored_geometry_gives_mirrored_lateral_loads) {
    // §1.4: the model is mirror-symmetric. Mirror the geometry (y of the hub and n_T), the state
    // (v, p, r, cg_y) and the loads must mirror: Fy, L, N change sign, Fx, Fz, M do not, to 1e-12
    // relative (same flops in a different order).
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto p = bo105();
    p.position.y() = 0.3;
    p.thrust_direction = Vec3(0.0, 1.0, 0.1).normalized();  // canted
    auto m = p;
    m.position.y() = -p.position.y();
    m.thrust_direction.y() = -p.thrust_direction.y();
    const TailRotor a(p), b(m);
    for (int i = 0; i < 200; ++i) {
        AirframeState s;
        s.velocity_air = Vec3(40 * u(gen), 20 * u(gen), 10 * u(gen));
        s.omega = Vec3(u(gen), u(gen), u(gen));
        s.cg = Vec3(0.1 * u(gen), 0.05 * u(gen), 0.1 * u(gen));
        AirframeState r = s;
        r.velocity_air.y() *= -1;
        r.omega.x() *= -1;
        r.omega.z() *= -1;
        r.cg.y() *= -1;
        const double th = 0.2 * u(gen), lam = 0.05 + 0.03 * u(gen);
        const auto la = a.evaluate(s, th, lam), lb = b.evaluate(r, th, lam);
        const double scale = 1e-12 * (la.loads.force.norm() + la.loads.moment.norm() + 1.0);
        EXPECT_NEAR(lb.loads.force.x(), la.loads.force.x(), scale);
        EXPECT_NEAR(lb.loads.force.y(), -la.loads.force.y(), scale);
        EXPECT_NEAR(lb.loads.force.z(), la.loads.force.z(), scale);
        EXPECT_NEAR(lb.loads.moment.x(), -la.loads.moment.x(), scale);
        EXPECT_NEAR(lb.loads.moment.y(), la.loads.moment.y(), scale);
        EXPECT_NEAR(lb.loads.moment.z(), -la.loads.moment.z(), scale);
        EXPECT_NEAR(lb.inflow_derivative, la.inflow_derivative, 1e-12 * (std::abs(la.inflow_derivative) + 1.0));
    }
}

TEST(TailRotor, vortex_ring_flag_marks_descent_along_the_induced_flow_only) {
    // §6.2 flag: mu_n > 0 and lambda_T < 1.1 mu_n, or G <= 0. Puma (n_T = -y): sideward flight to
    // starboard moves the hub along -n_T.
    const TailRotor tr(puma());
    AirframeState s;
    EXPECT_FALSE(tr.evaluate(s, 9 * kDeg, 0.07).vortex_ring);  // hover
    s.velocity_air = Vec3(0, 16.0, 0);                          // mu_n = 16/203 = 0.079
    const auto o = tr.evaluate(s, 9 * kDeg, 0.07);
    EXPECT_NEAR(o.mu_n, 16.0 / (130.1 * 1.56), 1e-12);
    EXPECT_TRUE(o.vortex_ring);
    s.velocity_air = Vec3(0, -16.0, 0);  // to port: climb-like, no flag
    EXPECT_FALSE(tr.evaluate(s, 9 * kDeg, 0.07).vortex_ring);
}

TEST(TailRotor, rejects_non_physical_parameters) {
    auto p = bo105();
    p.radius = 0.0;
    EXPECT_THROW(TailRotor{p}, model::ModelError);
    p = bo105();
    p.thrust_direction = Vec3(0, 2, 0);
    EXPECT_THROW(TailRotor{p}, model::ModelError);
    p = bo105();
    p.inflow_model = TailRotorInflowModel::prescribed_tau;  // tau missing
    EXPECT_THROW(TailRotor{p}, model::ModelError);
}
