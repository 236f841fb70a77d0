// Blade-element loads and their transfer to the airframe (helicopter-model-spec.md §1.4, §4.1-4.6,
// §4.9, §4.10).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "rotor_test_support.hpp"

using namespace rotor_test;

TEST(MainRotorLoads, derived_constants_match_spec_4_10_MT_table) {
    const MainRotor puma(puma_rotor()), bo(bo105_rotor());
    // Tolerances: the table prints 4 significant figures.
    EXPECT_NEAR(puma.solidity(), 0.09169, 5e-6);
    EXPECT_NEAR(bo.solidity(), 0.07002, 5e-6);
    EXPECT_NEAR(puma.lock_number(1.225), 9.371, 5e-4);
    EXPECT_NEAR(bo.lock_number(1.225), 5.072, 5e-4);
    EXPECT_NEAR(puma.flap_frequency_ratio_squared(), 1.0516, 5e-5);
    EXPECT_NEAR(bo.flap_frequency_ratio_squared(), 1.2481, 5e-5);
    EXPECT_NEAR(8.0 * (puma.flap_frequency_ratio_squared() - 1.0) / puma.lock_number(1.225), 0.0440, 5e-5);
    EXPECT_NEAR(8.0 * (bo.flap_frequency_ratio_squared() - 1.0) / bo.lock_number(1.225), 0.3914, 5e-5);
}

TEST(MainRotorLoads, equal_annuli_segments_have_equal_area_and_midpoint_stations_spec_4_1) {
    MainRotorParameters p = bo105_rotor();
    p.root_cutout = 0.2 * p.radius;
    const MainRotor r(p);
    const auto& st = r.segment_stations();
    ASSERT_EQ(st.size(), 15u);
    const double r0 = p.root_cutout, R = p.radius;
    for (int j = 1; j <= 15; ++j) {
        const double lo = std::sqrt(r0 * r0 + (j - 1) * (R * R - r0 * r0) / 15.0);
        const double hi = std::sqrt(r0 * r0 + j * (R * R - r0 * r0) / 15.0);
        EXPECT_NEAR(st[j - 1], 0.5 * (lo + hi), 1e-12);
    }
    p.distribution = rotorsim::rotor::SegmentDistribution::equal_length;
    const MainRotor q(p);
    EXPECT_NEAR(q.segment_stations()[0], r0 + 0.5 * (R - r0) / 15.0, 1e-12);
}

TEST(MainRotorLoads, raising_lambda0_lowers_thrust_for_both_senses_spec_4_6_P) {
    // Bo105 rotor, shaft vertical, hover, flap zero, theta0 = 12 deg: 9097 N -> 4399 N for
    // lambda0 = 0.05 -> 0.06 (prototype). Tolerance 0.2 %: same discretisation and polar, the
    // (P) value is printed to 4 figures.
    for (int s : {+1, -1}) {
        MainRotorParameters p = shaft_vertical(bo105_rotor());
        p.rotation_sense = s;
        RotorRig rig(p);
        rig.u.theta0 = 12.0 * kDeg;
        auto x = rig.initial();
        x[MainRotor::lambda0] = 0.05;
        const double t05 = rig.loads(x).thrust;
        x[MainRotor::lambda0] = 0.06;
        const double t06 = rig.loads(x).thrust;
        std::printf("s=%+d: T(0.05) = %.1f N (P 9097), T(0.06) = %.1f N (P 4399)\n", s, t05, t06);
        EXPECT_NEAR(t05, 9097.0, 0.002 * 9097.0);
        EXPECT_NEAR(t06, 4399.0, 0.002 * 4399.0);
        EXPECT_LT(t06, t05);
    }
}

TEST(MainRotorLoads, centre_spring_hub_moment_is_minus_half_nb_kbeta_times_tilt_spec_4_9_MT) {
    // e = 0, N_b = 4: (L_R, M_R) = -(N_b/2) K_beta (beta1s, beta1c) exactly (corrections §3). Shaft
    // vertical and hub at the cg so the body moment is the hub moment; s = +1 so R = H = B.
    MainRotorParameters p = shaft_vertical(bo105_rotor());
    p.hub_position.setZero();
    RotorRig rig(p);
    rig.u.theta0 = 10.0 * kDeg;
    auto x = rig.initial();
    for (double psi : {0.0, 0.3, 1.1}) {
        x[MainRotor::psi1] = psi;
        x[MainRotor::beta0] = 0.03;
        x[MainRotor::beta1s] = 0.011;
        x[MainRotor::beta1c] = -0.017;
        const auto l = rig.loads(x);
        EXPECT_NEAR(l.hub_moment_body.x(), -2.0 * p.flap_spring * 0.011, 1e-9 * p.flap_spring);
        EXPECT_NEAR(l.hub_moment_body.y(), -2.0 * p.flap_spring * -0.017, 1e-9 * p.flap_spring);
        EXPECT_NEAR(l.hub_moment_body.z(), l.torque, 1e-9);
    }
}

TEST(MainRotorLoads, reversed_rotor_direction_keeps_thrust_and_power_and_flips_the_torque_reaction_spec_1_4) {
    // Same rotor, same body-axis inputs, only s flipped: in hover with no cyclic the rotor is
    // axisymmetric, so thrust and power are identical, and the torque reaction on the airframe
    // (N_B = s Q with the shaft vertical) changes sign: a CCW rotor (s = +1) yaws the nose right.
    double q[2], t[2];
    for (int i = 0; i < 2; ++i) {
        MainRotorParameters p = shaft_vertical(puma_rotor());
        p.hub_position.setZero();
        p.rotation_sense = i == 0 ? +1 : -1;
        RotorRig rig(p);
        rig.u.theta0 = 12.0 * kDeg;
        auto x = rig.initial();
        const auto l = rig.loads(x);
        q[i] = l.at_cg.moment.z();
        t[i] = l.thrust;
        EXPECT_GT(l.torque, 0.0);
        EXPECT_NEAR(l.at_cg.moment.z(), p.rotation_sense * l.torque, 1e-9 * l.torque);
    }
    EXPECT_NEAR(t[0], t[1], 1e-12 * t[0]);
    EXPECT_NEAR(q[0], -q[1], 1e-12 * std::fabs(q[0]));
    EXPECT_GT(q[0], 0.0);
}

namespace {
// An arbitrary state with everything non-zero (spec §4.10 mirror test).
struct Arbitrary {
    std::vector<double> x;
    rotorsim::vehicle::AirframeState air;
    MainRotorControls u;
    Vec3 omega_dot;
};
Arbitrary arbitrary_state(const MainRotor& r, int s) {
    Arbitrary a;
    a.x.assign(r.state_count(), 0.0);
    const double xs[] = {0.37, 0.06, 0.012, -0.021, 0.15, -0.22, 0.31, 0.045, 0.008, 0.013};
    for (std::size_t i = 0; i < a.x.size(); ++i) a.x[i] = xs[i];
    // Lateral/directional body quantities change sign under the mirror (y -> -y): v, p, r, cg_y.
    a.air.velocity_air = Vec3(31.0, s * 4.5, 2.2);
    a.air.omega = Vec3(s * 0.21, -0.13, s * 0.17);
    a.air.cg = Vec3(0.11, s * 0.07, 0.05);
    a.air.density = 1.1;
    a.omega_dot = Vec3(s * 0.4, 0.3, s * -0.5);
    a.u = {11.0 * kDeg, 1.5 * kDeg, -0.8 * kDeg};  // R-frame controls: identical for the mirror
    return a;
}
}  // namespace

TEST(MainRotorLoads, mirror_image_rotor_gives_mirrored_loads_and_equal_rotor_derivatives_spec_4_10_P) {
    // Bo105 with lateral hub offset d_h,y = +0.04 m and an offset hinge (so the e > 0 shear is
    // exercised too) against its mirror: s = -1, every y-coordinate negated. Tolerance 1e-10
    // relative (spec): the R-frame arithmetic is identical, only rounding in the frame changes.
    for (double e : {0.0, 0.15}) {
        MainRotorParameters pa = bo105_rotor(InflowModel::pitt_peters_nonuniform);
        pa.hinge_offset = e;
        pa.flap_mass_moment = 60.0;
        pa.hub_position.y() = 0.04;
        MainRotorParameters pb = pa;
        pb.rotation_sense = -1;
        pb.hub_position.y() = -0.04;
        const MainRotor ra(pa), rb(pb);
        const Arbitrary a = arbitrary_state(ra, +1), b = arbitrary_state(rb, -1);
        const auto la = ra.loads(a.x, a.u, a.air), lb = rb.loads(b.x, b.u, b.air);
        const double fs = la.at_cg.force.norm(), ms = la.at_cg.moment.norm();
        EXPECT_NEAR(lb.at_cg.force.x(), la.at_cg.force.x(), 1e-10 * fs);
        EXPECT_NEAR(lb.at_cg.force.y(), -la.at_cg.force.y(), 1e-10 * fs);
        EXPECT_NEAR(lb.at_cg.force.z(), la.at_cg.force.z(), 1e-10 * fs);
        EXPECT_NEAR(lb.at_cg.moment.x(), -la.at_cg.moment.x(), 1e-10 * ms);
        EXPECT_NEAR(lb.at_cg.moment.y(), la.at_cg.moment.y(), 1e-10 * ms);
        EXPECT_NEAR(lb.at_cg.moment.z(), -la.at_cg.moment.z(), 1e-10 * ms);
        EXPECT_NEAR(lb.power, la.power, 1e-10 * std::fabs(la.power));
        EXPECT_NEAR(lb.tpp_tilt_starboard, -la.tpp_tilt_starboard, 1e-15);
        EXPECT_NEAR(lb.lambda_starboard, -la.lambda_starboard, 1e-15);
        std::vector<double> da(ra.state_count()), db(rb.state_count());
        ra.state_derivatives(a.x, la, a.omega_dot, da);
        rb.state_derivatives(b.x, lb, b.omega_dot, db);
        for (std::size_t i = 0; i < da.size(); ++i)
            EXPECT_NEAR(db[i], da[i], 1e-10 * (std::fabs(da[i]) + 1e-12)) << MainRotor::state_name(i);
        EXPECT_GT(std::fabs(la.at_cg.moment.x()), 1.0);  // the test is not vacuous
    }
}

TEST(MainRotorLoads, timing_of_one_loads_plus_derivatives_puma_15_segments) {
    // Performance budget (brief): the Puma FMU at >= 200x real time with 200 azimuth steps/rev.
    // Reported only (no assertion: a Debug/sanitizer build is ~20x slower); the Release figure is
    // what matters.
    RotorRig rig(puma_rotor(InflowModel::pitt_peters_nonuniform));
    const Arbitrary a = arbitrary_state(rig.rotor, -1);
    std::vector<double> x = a.x, xd(x.size());
    const int n = 20000;
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
        x[0] = 1e-4 * i;
        const auto l = rig.rotor.loads(x, a.u, a.air);
        rig.rotor.state_derivatives(x, l, a.omega_dot, xd);
        sink += xd[4] + l.thrust;
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
    std::printf("Puma main rotor, 4 blades x 15 segments: loads + state_derivatives = %.3f us (sink %g)\n", us, sink);
    EXPECT_TRUE(std::isfinite(sink));
}
