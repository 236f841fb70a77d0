// Tests of the stabiliser / fin lifting-surface law (src/airframe/lifting_surface.hpp),
// helicopter-model-spec.md §7 and its §7.4 oracles (MT). Parameters: spec §11 and §7.3 (CHOICE 19,
// 21, 28), cg at O so positions are the cg arms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "airframe/lifting_surface.hpp"
#include "model/model.hpp"
#include "test_angles.hpp"

using namespace rotorsim;
using airframe::LiftingSurface;
using airframe::LiftingSurfaceParameters;
using airframe::SurfacePlane;
using vehicle::AirframeState;
using vehicle::Vec3;

namespace {
constexpr double kPi = std::numbers::pi;
using rotorsim::test::kDeg;

LiftingSurfaceParameters bo105_tailplane() {
    LiftingSurfaceParameters p;
    p.plane = SurfacePlane::horizontal;
    p.position = Vec3(-4.640, 0.0, 0.0);
    p.area = 0.803;
    p.incidence = 4.0 * kDeg;
    p.lift_slope = 3.262;
    p.aspect_ratio = 8.1;
    return p;
}
LiftingSurfaceParameters bo105_fin() {
    LiftingSurfaceParameters p;
    p.plane = SurfacePlane::vertical;
    p.position = Vec3(-5.496, 0.0, -0.86);
    p.area = 0.805;
    p.incidence = -4.65 * kDeg;  // -s |beta_fn0|, s = +1
    p.lift_slope = 2.704;
    return p;
}
LiftingSurfaceParameters puma_tailplane() {
    LiftingSurfaceParameters p;
    p.plane = SurfacePlane::horizontal;
    p.position = Vec3(-9.0375, -1.055, -1.5);  // port side only
    p.area = 1.34;
    p.incidence = -1.5 * kDeg;
    p.lift_slope = 3.7;
    p.lift_cubic = -3.92;
    return p;
}
LiftingSurfaceParameters puma_fin() {
    LiftingSurfaceParameters p;
    p.plane = SurfacePlane::vertical;
    p.position = Vec3(-9.0375, 0.0, -1.0);
    p.area = 1.395;
    p.incidence = 1.0 * kDeg;  // -s |beta_fn0|, s = -1
    p.lift_slope = 3.5;
    return p;
}
AirframeState flight(const Vec3& v) {
    AirframeState s;
    s.velocity_air = v;
    return s;
}
}  // namespace

TEST(LiftingSurface, bo105_tailplane_at_50mps_matches_spec_7_4) {
    // §7.4 (MT): alpha_e = 4 deg, C_L = 0.2277, p_d = 1531.25 Pa, L = 280.0 N -> F_z = -280.0 N,
    // M = -1299.3 N m (nose down) at x = -4.640 m. Tolerance: half a unit in the printed digit.
    const LiftingSurface hs(bo105_tailplane());
    const auto o = hs.evaluate(flight(Vec3(50.0, 0, 0)));
    EXPECT_NEAR(o.alpha, 4.0 * kDeg, 1e-15);
    EXPECT_NEAR(o.coefficients.cl, 0.2277, 5e-5);
    EXPECT_NEAR(o.dynamic_pressure, 1531.25, 1e-9);
    EXPECT_NEAR(o.loads.force.z(), -280.0, 0.05);
    EXPECT_NEAR(o.loads.moment.y(), -1299.3, 0.05);
    // Induced drag C_L^2/(0.8 pi AR) (CHOICE 18), AR 8.1 -> D = 3.13 N, along -x.
    EXPECT_NEAR(o.loads.force.x(), -1531.25 * 0.803 * o.coefficients.cl * o.coefficients.cl / (0.8 * kPi * 8.1), 1e-9);
    EXPECT_NEAR(o.loads.force.y(), 0.0, 1e-15);
    std::printf("[ measured ] Bo105 tailplane: C_L %.5f F_z %.3f N M %.3f N m\n", o.coefficients.cl, o.loads.force.z(), o.loads.moment.y());
}

TEST(LiftingSurface, bo105_fin_in_sideward_flight_at_20mps_stays_bounded_as_spec_7_4) {
    // §7.4 (MT): gamma_fn = 90 deg, alpha_e = 85.35 deg, C_L = 0.1778, C_D = 1.9869,
    // F_y = -391.9 N, F_x = +35.1 N. The thesis's linear law would give C_L = 2.704*1.4896 = 4.03.
    const LiftingSurface fin(bo105_fin());
    const auto o = fin.evaluate(flight(Vec3(0.0, 20.0, 0)));
    EXPECT_NEAR(o.flow_angle, 90.0 * kDeg, 1e-15);
    EXPECT_NEAR(o.alpha, 85.35 * kDeg, 1e-14);
    EXPECT_NEAR(o.coefficients.cl, 0.1778, 5e-5);
    EXPECT_NEAR(o.coefficients.cd, 1.9869, 5e-5);
    EXPECT_NEAR(o.loads.force.y(), -391.9, 0.05);
    EXPECT_NEAR(o.loads.force.x(), 35.1, 0.05);
    EXPECT_NEAR(o.loads.force.z(), 0.0, 1e-15);
    std::printf("[ measured ] Bo105 fin sideward: C_L %.5f C_D %.5f F_y %.3f F_x %.3f\n", o.coefficients.cl, o.coefficients.cd,
                o.loads.force.y(), o.loads.force.x());
}

TEST(LiftingSurface, puma_tailplane_cubic_law_peaks_near_16p7deg) {
    // §7.3 CHOICE 21: C_L = 3.7(alpha - 3.92 alpha^3) peaks at 0.72 near 16.7 deg, 0.675 at 20 deg
    // (below the blend, the law itself); printed to 2-3 digits.
    const LiftingSurface hs(puma_tailplane());
    EXPECT_NEAR(hs.coefficients(20.0 * kDeg).cl, 0.675, 5e-4);
    double best = 0.0, at = 0.0;
    for (double a = 10.0; a <= 20.0; a += 0.01) {
        const double cl = hs.coefficients(a * kDeg).cl;
        if (cl > best) { best = cl; at = a; }
    }
    EXPECT_NEAR(best, 0.72, 5e-3);
    EXPECT_NEAR(at, 16.7, 0.05);
}

TEST(LiftingSurface, forces_are_continuous_through_blend_and_reversed_flow) {
    // §7.4: with Delta alpha_b > 0 the coefficients are continuous in alpha through +-20 deg,
    // +-26 deg and +-180 deg. Sweep at 1e-4 deg: a continuous law moves by at most slope*step
    // (|dC/dalpha| < 5 for every law here -> 1e-5); a jump like the thesis's hard switch (0.5) fails.
    for (const auto& p : {bo105_tailplane(), bo105_fin(), puma_tailplane(), puma_fin()}) {
        const LiftingSurface s(p);
        const double step = 1e-4 * kDeg;
        for (double centre : {-180.0, -26.0, -20.0, 20.0, 26.0, 180.0}) {
            auto prev = s.coefficients((centre - 0.5) * kDeg);
            for (double a = (centre - 0.5) * kDeg + step; a <= (centre + 0.5) * kDeg; a += step) {
                const auto c = s.coefficients(a);
                ASSERT_LT(std::abs(c.cl - prev.cl), 1e-5) << centre;
                ASSERT_LT(std::abs(c.cd - prev.cd), 1e-5) << centre;
                prev = c;
            }
        }
    }
}

TEST(LiftingSurface, loads_stay_finite_and_continuous_all_round_at_20mps) {
    // Issue: sideward flight at 20 m/s, fin loads stay finite. Sweep the flow direction all the way
    // round in both planes (sideslip +-180 deg, angle of attack +-180 deg) at 20 m/s, 0.01 deg
    // steps: every force bounded by p_d S sqrt(C_L,max^2 + C_D,max^2) (C_L <= 1.1 or the small-angle
    // peak, C_D <= 2 + induced), and neighbouring forces differ by < 1 N (continuity; the largest
    // force slope is ~ p_d S * 2 * 2 /rad ~ 1000 N/rad -> 0.2 N per step).
    for (const auto& p : {bo105_tailplane(), bo105_fin(), puma_tailplane(), puma_fin()}) {
        const LiftingSurface s(p);
        const double bound = 245.0 * p.area * std::hypot(1.2, 2.3);
        for (int plane = 0; plane < 2; ++plane) {
            Vec3 prev = Vec3::Zero();
            for (int i = -18000; i <= 18000; ++i) {
                const double ang = i * 0.01 * kDeg;
                const Vec3 v = plane == 0 ? Vec3(20 * std::cos(ang), 20 * std::sin(ang), 0) : Vec3(20 * std::cos(ang), 0, 20 * std::sin(ang));
                const auto o = s.evaluate(flight(v));
                ASSERT_TRUE(o.loads.force.allFinite() && o.loads.moment.allFinite());
                ASSERT_LT(o.loads.force.norm(), bound);
                if (i > -18000) {
                    ASSERT_LT((o.loads.force - prev).norm(), 1.0) << ang / kDeg;
                }
                prev = o.loads.force;
            }
        }
    }
}

TEST(LiftingSurface, backward_flight_gives_forward_drag_and_download_on_leading_edge_up_surface) {
    // §7.2: in backward flight gamma ~ 180 deg, drag acts along +x and a leading-edge-up surface
    // gives a download (+z).
    const LiftingSurface hs(bo105_tailplane());
    const auto o = hs.evaluate(flight(Vec3(-30.0, 0, 0)));
    EXPECT_NEAR(std::abs(o.flow_angle), kPi, 1e-15);
    EXPECT_GT(o.loads.force.x(), 0.0);
    EXPECT_GT(o.loads.force.z(), 0.0);
}

TEST(LiftingSurface, side_force_opposes_sideslip_and_fin_incidence_unloads_the_tail_rotor) {
    // §7.3: side force opposes sideslip. CHOICE 19: at zero sideslip in forward flight the fin's
    // side force points along the tail-rotor thrust n_T = (0, s, 0): starboard for the Bo105
    // (s = +1), port for the Puma (s = -1).
    const LiftingSurface b(bo105_fin()), p(puma_fin());
    const double y0 = b.evaluate(flight(Vec3(40, 0, 0))).loads.force.y();
    EXPECT_LT(b.evaluate(flight(Vec3(40, 3, 0))).loads.force.y(), y0);   // Y_v < 0
    EXPECT_GT(b.evaluate(flight(Vec3(40, -3, 0))).loads.force.y(), y0);
    EXPECT_LT(b.evaluate(flight(Vec3(40, 6, 0))).loads.force.y(), 0.0);  // past the incidence
    EXPECT_GT(b.evaluate(flight(Vec3(40, 0, 0))).loads.force.y(), 0.0);
    EXPECT_LT(p.evaluate(flight(Vec3(40, 0, 0))).loads.force.y(), 0.0);
    // ... and with it a yawing moment of the tail rotor's sign (Bo105 N < 0, Puma N > 0).
    EXPECT_LT(b.evaluate(flight(Vec3(40, 0, 0))).loads.moment.z(), 0.0);
    EXPECT_GT(p.evaluate(flight(Vec3(40, 0, 0))).loads.moment.z(), 0.0);
}

TEST(LiftingSurface, puma_port_stabiliser_lift_makes_roll_and_yaw_moments) {
    // §7.2: on the port side only (y = -1.055 m) the stabiliser's force gives rolling and yawing
    // moments through d x F. M = d x F, checked component-wise.
    const LiftingSurface hs(puma_tailplane());
    const auto o = hs.evaluate(flight(Vec3(50, 0, 3)));
    const Vec3 d(-9.0375, -1.055, -1.5), f = o.loads.force;
    EXPECT_NEAR(o.loads.moment.x(), d.y() * f.z() - d.z() * f.y(), 1e-10);
    EXPECT_NEAR(o.loads.moment.z(), d.x() * f.y() - d.y() * f.x(), 1e-10);
    EXPECT_GT(std::abs(o.loads.moment.x()), 100.0);
}

TEST(LiftingSurface, body_rates_change_the_local_flow_angle) {
    // V_c = V_a + w x d: a pitch rate q at the tail (x = -4.64) adds w_c = -q d_x = +4.64 q: more
    // incidence, more lift (pitch damping, M_q < 0).
    const LiftingSurface hs(bo105_tailplane());
    AirframeState s = flight(Vec3(50, 0, 0));
    s.omega = Vec3(0, 0.2, 0);
    const auto o = hs.evaluate(s);
    EXPECT_NEAR(o.flow_angle, std::atan2(4.64 * 0.2, 50.0), 1e-14);
    EXPECT_LT(o.loads.moment.y(), hs.evaluate(flight(Vec3(50, 0, 0))).loads.moment.y());
}

TEST(LiftingSurface, wash_hook_reduces_the_effective_angle) {
    // CHOICE 20 hook: alpha_e = gamma + incidence - epsilon; zero by default.
    const LiftingSurface hs(bo105_tailplane());
    const auto o = hs.evaluate(flight(Vec3(50, 0, 0)), 1.0 * kDeg);
    EXPECT_NEAR(o.alpha, 3.0 * kDeg, 1e-15);
}

TEST(LiftingSurface, mirrored_fin_gives_mirrored_lateral_loads) {
    // §1.4 mirror: s -> -s mirrors the fin incidence (beta_fn0 = -s|beta_fn0|) and y positions;
    // mirrored states (v, p, r, cg_y) must give Fy, L, N of opposite sign and equal Fx, Fz, M to
    // 1e-12 relative. Also for an off-centre stabiliser.
    std::mt19937 gen(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto p : {bo105_fin(), puma_tailplane()}) {
        p.position.y() = 0.4;
        auto m = p;
        m.position.y() = -p.position.y();
        if (p.plane == SurfacePlane::vertical) m.incidence = -p.incidence;
        const LiftingSurface a(p), b(m);
        for (int i = 0; i < 500; ++i) {
            AirframeState s;
            s.velocity_air = Vec3(30 * u(gen), 30 * u(gen), 10 * u(gen));
            s.omega = Vec3(u(gen), u(gen), u(gen));
            s.cg = Vec3(0.1 * u(gen), 0.05 * u(gen), 0.1 * u(gen));
            AirframeState r = s;
            r.velocity_air.y() *= -1;
            r.omega.x() *= -1;
            r.omega.z() *= -1;
            r.cg.y() *= -1;
            const auto la = a.evaluate(s).loads, lb = b.evaluate(r).loads;
            const double tol = 1e-12 * (la.force.norm() + la.moment.norm() + 1.0);
            EXPECT_NEAR(lb.force.x(), la.force.x(), tol);
            EXPECT_NEAR(lb.force.y(), -la.force.y(), tol);
            EXPECT_NEAR(lb.force.z(), la.force.z(), tol);
            EXPECT_NEAR(lb.moment.x(), -la.moment.x(), tol);
            EXPECT_NEAR(lb.moment.y(), la.moment.y(), tol);
            EXPECT_NEAR(lb.moment.z(), -la.moment.z(), tol);
        }
    }
}

TEST(LiftingSurface, rejects_non_physical_parameters) {
    auto p = bo105_fin();
    p.area = -1.0;
    EXPECT_THROW(LiftingSurface{p}, model::ModelError);
    p = bo105_fin();
    p.blend_start = 88.0 * kDeg;  // + 6 deg passes 90 deg
    EXPECT_THROW(LiftingSurface{p}, model::ModelError);
}
