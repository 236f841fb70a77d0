// Pitt-Peters inflow and hover momentum theory (helicopter-model-spec.md §5, §4.10, §5.6).
#include <gtest/gtest.h>

#include <cstdio>

#include "rotor/pitt_peters_inflow.hpp"
#include "rotor_test_support.hpp"

using namespace rotor_test;
using rotorsim::rotor::inflow_derivatives;
using rotorsim::rotor::InflowParameters;
using rotorsim::rotor::mass_flow;

namespace {
// Steady 3-state inflow for fixed mass-flow parameters: the derivative is affine in lambda, so one
// Newton step with an exact (finite-difference of an affine map) Jacobian solves it.
Vec3 steady_fixed_mass_flow(const InflowParameters& p, const rotorsim::rotor::MassFlow& f, const Vec3& c) {
    Vec3 d0;
    inflow_derivatives(p, f, 1.0, Vec3::Zero(), c, d0);
    Eigen::Matrix3d j;
    for (int k = 0; k < 3; ++k) {
        Vec3 d;
        inflow_derivatives(p, f, 1.0, Vec3::Unit(k), c, d);
        j.col(k) = d - d0;
    }
    return j.fullPivLu().solve(-d0);
}
}  // namespace

TEST(PittPetersInflow, forward_flight_steady_ratio_lambda1c_over_lambda0_is_15pi_over_32_tan_half_chi_spec_5_6_MT) {
    InflowParameters p;
    const Vec3 mu(0.1, 0.0, 0.0);
    const auto f = mass_flow(p, 0.03, mu);
    const Vec3 lam = steady_fixed_mass_flow(p, f, Vec3(0.006, 0.0, 0.0));
    EXPECT_GT(lam(2), 0.0);  // more inflow at the rear (P)
    EXPECT_NEAR(lam(2) / lam(0), 15.0 * kPi / 32.0 * std::tan(0.5 * f.wake_skew), 1e-12);
    EXPECT_NEAR(lam(1), 0.0, 1e-15);
}

TEST(PittPetersInflow, front_loading_lowers_lambda1c_and_raises_lambda0_spec_5_6_P) {
    // C_M = -5e-4, C_T = 0.006, mu = 0.1, mass flow at lambda0 = 0.03: (P) d lambda0 = +0.0024,
    // d lambda1c = -0.0040. Exact (MT, fixed mass flow): d lambda = L_Lambda diag(1/nu) (0, 0, C_M),
    // i.e. d lambda0 = L13 C_M/nu1 = +0.00242, d lambda1c = L33 C_M/nu1 = -0.003950 (the (P) print
    // rounds the boundary value -0.00395 to -0.0040). Asserted: the closed form to 1e-12, and (P) to
    // one printed digit (1e-4).
    InflowParameters p;
    const auto f = mass_flow(p, 0.03, Vec3(0.1, 0.0, 0.0));
    const Vec3 a = steady_fixed_mass_flow(p, f, Vec3(0.006, 0.0, 0.0));
    const Vec3 b = steady_fixed_mass_flow(p, f, Vec3(0.006, 0.0, -5e-4));
    std::printf("front loading: dlambda0 = %+.5f (P +0.0024), dlambda1c = %+.5f (P -0.0040)\n", b(0) - a(0), b(2) - a(2));
    const Eigen::Matrix3d l = rotorsim::rotor::pitt_peters_gain_matrix(f);
    EXPECT_NEAR(b(0) - a(0), l(0, 2) * -5e-4 / f.nu1, 1e-12);
    EXPECT_NEAR(b(2) - a(2), l(2, 2) * -5e-4 / f.nu1, 1e-12);
    EXPECT_NEAR(b(0) - a(0), 0.0024, 1e-4);
    EXPECT_NEAR(b(2) - a(2), -0.0040, 1e-4);
}

TEST(PittPetersInflow, sideward_flight_gives_more_inflow_downwind_and_no_cosine_term_spec_5_6_P) {
    InflowParameters p;
    const auto f = mass_flow(p, 0.03, Vec3(0.0, 0.1, 0.0));
    EXPECT_NEAR(f.cos_sideslip, 0.0, 1e-15);  // Lambda = 90 deg
    EXPECT_NEAR(f.sin_sideslip, 1.0, 1e-15);
    const Vec3 lam = steady_fixed_mass_flow(p, f, Vec3(0.006, 0.0, 0.0));
    EXPECT_LT(lam(1), 0.0);
    EXPECT_NEAR(lam(2), 0.0, 1e-15);
    // Same magnitude as the forward-flight lambda1c (the sideward change only rotates L).
    const Vec3 fwd = steady_fixed_mass_flow(p, mass_flow(p, 0.03, Vec3(0.1, 0.0, 0.0)), Vec3(0.006, 0.0, 0.0));
    EXPECT_NEAR(-lam(1), fwd(2), 1e-14);
}

TEST(PittPetersInflow, wake_skew_is_clipped_at_chi_max_and_reported_spec_5_3_CHOICE_13) {
    InflowParameters p;
    const auto f = mass_flow(p, 0.01, Vec3(0.3, 0.0, 0.05));  // mu_ir < 0: windmill side
    EXPECT_TRUE(f.wake_skew_clipped);
    EXPECT_NEAR(f.wake_skew, 85.0 * kDeg, 1e-15);
    Vec3 d;
    inflow_derivatives(p, f, 27.0, Vec3(0.01, 0.0, 0.0), Vec3(0.005, 0.0, 0.0), d);
    EXPECT_TRUE(d.allFinite());
}

TEST(PittPetersInflow, momentum_time_constants_of_the_uniform_options_spec_5_4_5_6_MT) {
    // Hover, thrust held: d lambda0_dot / d lambda0 = -1/tau. Pitt-Peters uniform: tau = 0.849/(4
    // lambda0 Omega) = 0.1388 s (Puma, lambda0 = 0.05663). Quasi-dynamic: tau = tau_mr exactly.
    for (auto model : {rotorsim::rotor::InflowModel::pitt_peters_uniform, rotorsim::rotor::InflowModel::quasi_dynamic_uniform}) {
        InflowParameters p;
        p.model = model;
        p.time_constant = 0.14;
        const double l0 = 0.05663, h = 1e-7, ct = 2 * l0 * l0;
        Vec3 dp, dm;
        inflow_derivatives(p, mass_flow(p, l0 + h, Vec3::Zero()), 27.0, Vec3(l0 + h, 0, 0), Vec3(ct, 0, 0), dp);
        inflow_derivatives(p, mass_flow(p, l0 - h, Vec3::Zero()), 27.0, Vec3(l0 - h, 0, 0), Vec3(ct, 0, 0), dm);
        const double tau = -2 * h / (dp(0) - dm(0));
        const double expected = model == rotorsim::rotor::InflowModel::pitt_peters_uniform ? 0.1388 : 0.14;
        EXPECT_NEAR(tau, expected, 1e-4);  // 0.1388 printed to 4 figures
    }
}

namespace {
struct HoverCase {
    const char* name;
    MainRotorParameters p;
    double mass, theta0_p, beta0_p, power_p;  // (P) table of §4.10, deg, deg, kW
};
}  // namespace

TEST(PittPetersInflow, hover_uniform_inflow_matches_momentum_theory_and_prototype_spec_4_10_5_6_MT_P) {
    // Rotor alone, shaft vertical, zero airspeed, Pitt-Peters uniform inflow, collective solved for
    // T = m g0. Checks:
    //  * lambda0 Omega R = sqrt(T/(2 rho A)) to 1e-6 relative (spec §4.10; the 5 % is looser);
    //  * P within 10 % of T v_i + sigma c_d0/8 rho A (Omega R)^3 (issue);
    //  * collective within 0.02 deg, coning within 0.01 deg, power within 0.3 % of the prototype
    //    (printed precision plus the secant tolerance);
    //  * coning within 0.02 deg of the closed form of §4.8. The spec says "agrees to 0.01 deg"; the
    //    closed form drops O(beta0^2) terms (cos^2 beta0 in U_T, sin 2beta0/2 in the centrifugal
    //    moment, each ~0.5-0.7 % of beta0 = 0.03 deg at the Puma's 4.9 deg, partly cancelling): the
    //    Puma difference is 0.012 deg (the prototype's own 4.90 deg agrees with this model to 0.001).
    //  * collective within 0.2 deg of the BEMT estimate (MT, neglects drag and the nonlinear phi).
    //  * 3-state inflow at the same collective gives the same lambda0 (hover inflow is uniform).
    const HoverCase cases[] = {
        {"Puma 5805", shaft_vertical(puma_rotor()), 5805.0, 15.15, 4.90, 847.5},
        {"Bo105 2200", shaft_vertical(bo105_rotor()), 2200.0, 14.24, 2.45, 310.4},
        {"Bo105 2096", shaft_vertical(bo105_rotor()), 2096.0, 13.95, 2.35, 293.1},
    };
    for (const HoverCase& c : cases) {
        RotorRig rig(c.p);
        auto x = rig.initial();
        const double thrust = c.mass * kG0;
        const double th0 = hover_collective(rig, thrust, x, 14.0 * kDeg);
        const Averages a = rig.settle(x, 0.5);
        const double rho = 1.225, area = rig.rotor.disc_area(), omr = c.p.rotor_speed * c.p.radius;
        const double vi_mt = std::sqrt(a.thrust / (2 * rho * area));
        const double vi = x[MainRotor::lambda0] * omr;
        const double sigma = rig.rotor.solidity();
        const double p_mt = a.thrust * vi_mt + sigma * 0.0087 / 8.0 * rho * area * omr * omr * omr;
        const double gam = rig.rotor.lock_number(rho), lb2 = rig.rotor.flap_frequency_ratio_squared();
        const double b0_cf = (gam / 8 * (th0 + 0.8 * c.p.twist - 4.0 / 3.0 * x[MainRotor::lambda0]) +
                              (lb2 - 1) * c.p.precone) / lb2;
        const double ct = a.thrust / (rho * area * omr * omr);
        const double th_bemt = 6 * ct / (sigma * c.p.section.lift_slope) + 1.5 * std::sqrt(ct / 2) - 0.75 * c.p.twist;
        std::printf("%s: theta0 %.3f deg (P %.2f, BEMT %.2f), v_i %.4f m/s (MT %.4f), beta0 %.3f deg (P %.2f, "
                    "closed form %.3f), P %.1f kW (P %.1f; MT+profile %.1f)\n",
                    c.name, th0 / kDeg, c.theta0_p, th_bemt / kDeg, vi, vi_mt, x[MainRotor::beta0] / kDeg, c.beta0_p,
                    b0_cf / kDeg, a.power / 1e3, c.power_p, p_mt / 1e3);
        EXPECT_NEAR(a.thrust, thrust, 1e-6 * thrust);
        EXPECT_NEAR(vi, vi_mt, 1e-6 * vi_mt);
        EXPECT_NEAR(x[MainRotor::lambda0], std::sqrt(ct / 2), 1e-6 * x[MainRotor::lambda0]);
        EXPECT_NEAR(a.power, p_mt, 0.10 * p_mt);
        EXPECT_NEAR(th0 / kDeg, c.theta0_p, 0.02);
        EXPECT_NEAR(x[MainRotor::beta0] / kDeg, c.beta0_p, 0.01);
        EXPECT_NEAR(a.power / 1e3, c.power_p, 0.003 * c.power_p);
        EXPECT_NEAR(x[MainRotor::beta0], b0_cf, 0.02 * kDeg);
        EXPECT_NEAR(th0, th_bemt, 0.2 * kDeg);

        MainRotorParameters q = c.p;
        q.inflow.model = InflowModel::pitt_peters_nonuniform;
        RotorRig rig3(q);
        rig3.u = rig.u;
        auto x3 = rig3.initial();
        rig3.settle(x3, 3.0);
        EXPECT_NEAR(x3[MainRotor::lambda0], x[MainRotor::lambda0], 1e-6 * x[MainRotor::lambda0]);
        EXPECT_NEAR(x3[MainRotor::lambda1s], 0.0, 1e-9);
        EXPECT_NEAR(x3[MainRotor::lambda1c], 0.0, 1e-9);
        q.inflow.model = InflowModel::quasi_dynamic_uniform;
        RotorRig rigq(q);
        rigq.u = rig.u;
        auto xq = rigq.initial();
        rigq.settle(xq, 3.0);
        EXPECT_NEAR(xq[MainRotor::lambda0], x[MainRotor::lambda0], 1e-6 * x[MainRotor::lambda0]);
    }
}

TEST(PittPetersInflow, closed_loop_uniform_inflow_time_constant_with_blade_element_feedback_spec_5_6_MT) {
    // Flap frozen at the hover equilibrium; tau = -1/(d lambda0_dot/d lambda0) against the MT
    // 0.849/(Omega (4 lambda0 + a0 sigma/4)) (~0.088 s Puma, 0.063 s Bo105). Tolerance 5 %: the MT
    // thrust slope -sigma a0/4 is the small-angle linear one (no drag, no twist/phi nonlinearity).
    for (auto [p, mass] : {std::pair{shaft_vertical(puma_rotor()), 5805.0}, std::pair{shaft_vertical(bo105_rotor()), 2200.0}}) {
        RotorRig rig(p);
        auto x = rig.initial();
        hover_collective(rig, mass * kG0, x, 14.0 * kDeg);
        rig.freeze_flap = true;
        const double h = 1e-6;
        auto xp = x, xm = x;
        xp[MainRotor::lambda0] += h;
        xm[MainRotor::lambda0] -= h;
        std::vector<double> dp(x.size()), dm(x.size());
        rig.derivatives(xp, dp);
        rig.derivatives(xm, dm);
        const double tau = -2 * h / (dp[MainRotor::lambda0] - dm[MainRotor::lambda0]);
        const double l0 = x[MainRotor::lambda0];
        const double mt = 0.849 / (p.rotor_speed * (4 * l0 + p.section.lift_slope * rig.rotor.solidity() / 4));
        std::printf("closed-loop tau = %.4f s (MT %.4f s)\n", tau, mt);
        EXPECT_NEAR(tau, mt, 0.05 * mt);
    }
}

TEST(PittPetersInflow, harmonic_inflow_gain_and_sign_for_a_lateral_load_both_senses_spec_5_6_MT_P) {
    // Puma rotor, lambda0 = 0.0566, theta0 = 15 deg, flap frozen at zero, +1 deg theta1s: C_L =
    // +5.7e-4 and steady lambda1s = +0.0065 for both senses (P); gain 1/(1 + sigma a0/(16 lambda0))
    // = 0.633 (MT), 0.634 (P). Tolerances: half the printed last digit for C_L and lambda1s; 1 % on
    // the gain (lambda0 drifts slightly while the inflow settles).
    for (int s : {+1, -1}) {
        MainRotorParameters p = shaft_vertical(puma_rotor(InflowModel::pitt_peters_nonuniform));
        p.rotation_sense = s;
        RotorRig rig(p);
        rig.freeze_flap = true;
        rig.u.theta0 = 15.0 * kDeg;
        rig.u.theta1s = 1.0 * kDeg;
        auto x = rig.initial();
        x[MainRotor::lambda0] = 0.0566;
        const double cl_open = rig.loads(x).cl;
        const Averages a = rig.settle(x, 3.0);
        const double l0 = a.x[MainRotor::lambda0];
        const double gain = a.x[MainRotor::lambda1s] / (cl_open / l0);
        const double gain_mt = 1.0 / (1.0 + rig.rotor.solidity() * 5.73 / (16 * l0));
        std::printf("s=%+d: C_L(open) = %.3e (P 5.7e-4), lambda1s = %.5f (P 0.0065), lambda0 = %.5f, gain %.4f (MT %.4f, P 0.634)\n",
                    s, cl_open, a.x[MainRotor::lambda1s], l0, gain, gain_mt);
        EXPECT_NEAR(cl_open, 5.7e-4, 0.05e-4);
        EXPECT_GT(a.x[MainRotor::lambda1s], 0.0);  // extra lift at psi = 90 deg -> lambda1s > 0
        EXPECT_NEAR(a.x[MainRotor::lambda1s], 0.0065, 0.00005);
        EXPECT_NEAR(gain, 0.634, 0.01 * 0.634);
    }
}

// The identities that replace tan and atan2 in mass_flow (issue 17): zeta = tan(chi/2) and the
// sideslip rotation (cos, sin) = (mu_x, mu_y)/mu_ar, against the trigonometric definitions.
TEST(PittPetersInflow, half_skew_tangent_and_sideslip_rotation_match_their_trigonometric_definitions) {
    InflowParameters p;
    for (double mu_ar : {0.0, 1e-6, 0.05, 0.2, 0.4}) {
        for (double lambda0 : {0.001, 0.02, 0.06}) {
            for (double mu_z : {-0.05, 0.0, 0.03, 0.1}) {
                for (double side : {0.0, 0.7, -2.5}) {
                    const Vec3 mu(mu_ar * std::cos(side), mu_ar * std::sin(side), mu_z);
                    const auto f = mass_flow(p, lambda0, mu);
                    EXPECT_NEAR(f.tan_half_skew, std::tan(0.5 * f.wake_skew), 1e-15 * (1.0 + f.tan_half_skew))
                        << mu_ar << " " << lambda0 << " " << mu_z;
                    if (mu_ar > 0.0) {
                        EXPECT_NEAR(f.cos_sideslip, std::cos(side), 2e-16);
                        EXPECT_NEAR(f.sin_sideslip, std::sin(side), 2e-16);
                    } else {
                        EXPECT_EQ(f.cos_sideslip, 1.0);
                        EXPECT_EQ(f.sin_sideslip, 0.0);
                    }
                }
            }
        }
    }
}
