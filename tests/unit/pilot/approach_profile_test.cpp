// The three-phase approach reference against the thesis's tables (Van Hoydonck 2006, Tables
// 7.2-7.5) and the independently re-derived numbers of seed-000-corrections section 5.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "pilot/approach_profile.hpp"

using namespace rotorsim::pilot;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST(ApproachProfile, phase1_derived_parameters_match_table_7_3_as_re_derived) {
    const ApproachProfile p;
    const auto& d = p.derived();
    // corrections §5: t_I = 131.43 s, X_end = 2957.14 m, c_t = 0.16945, dt1 = 22.27 s, dt2 = 86.89 s,
    // a_x2 = -0.3206, a_z2 = 0.01680 (printed ".168"), a_z1 = 0.1563 m/s^2.
    EXPECT_NEAR(d.phase1_time, 131.43, 0.005);
    EXPECT_NEAR(d.distance, 2957.14, 0.005);
    EXPECT_NEAR(d.transition_fraction, 0.16945, 5e-5);
    EXPECT_NEAR(d.dt1, 22.27, 0.005);
    EXPECT_NEAR(d.dt3, 22.27, 0.005);
    EXPECT_NEAR(d.dt2, 86.89, 0.005);
    EXPECT_NEAR(d.ax2, -0.3206, 5e-5);
    EXPECT_NEAR(d.az2, 0.01680, 5e-6);
    EXPECT_NEAR(d.az1, 0.1563, 5e-5);
    // Horizontal speed along the reference: 34.3, 17.9, 5.5, 5.1 m/s at 29, 80, 121, 125 s.
    EXPECT_NEAR(p.at(29).velocity[0], 34.3, 0.05);
    EXPECT_NEAR(p.at(80).velocity[0], 17.9, 0.05);
    EXPECT_NEAR(p.at(121).velocity[0], 5.5, 0.05);
    EXPECT_NEAR(p.at(125).velocity[0], 5.1, 0.05);
    // Peak descent rate about 1.67 m/s.
    double vmax = 0;
    for (double t = 0; t < d.phase1_time; t += 0.01) vmax = std::max(vmax, p.at(t).velocity[2]);
    EXPECT_NEAR(vmax, 1.67, 0.01);
}

TEST(ApproachProfile, phase1_end_conditions_alongside_the_ship_at_ship_speed) {
    const ApproachProfile p;
    const double t = p.derived().t_phase1_end;
    const auto r = p.at(t);
    const auto s = p.nominal_spot_position(t);
    EXPECT_NEAR(r.velocity[0], 5.0, 1e-9);
    EXPECT_NEAR(r.velocity[1], 0.0, 1e-12);
    EXPECT_NEAR(r.velocity[2], 0.0, 1e-9);  // (7.26)
    EXPECT_NEAR(-r.position[2], 20.0, 1e-6);  // (7.27)
    EXPECT_NEAR(r.position[0], s[0], 1e-6);   // (7.19): x coincides with the ship
    EXPECT_NEAR(s[1] - r.position[1], 30.0, 1e-12);  // 30 m to the left of the spot
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.acceleration[static_cast<std::size_t>(k)], 0.0, 1e-9);
    const auto r0 = p.at(0);
    EXPECT_DOUBLE_EQ(r0.velocity[0], 40.0);
    EXPECT_DOUBLE_EQ(r0.position[2], -120.0);
    EXPECT_EQ(r0.phase, 1);
}

TEST(ApproachProfile, glide_path_is_3_deg_on_the_steady_segment) {
    const ApproachProfile p;
    const auto& d = p.derived();
    // (7.25): the vertical deceleration is the horizontal one times tan(gamma_d).
    EXPECT_NEAR(d.az2 / std::abs(d.ax2), std::tan(3.0 * kDeg), 1e-12);
    const auto r = p.at(d.dt1 + 0.5 * d.dt2);
    EXPECT_NEAR(r.acceleration[2] / r.acceleration[0], std::tan(3.0 * kDeg), 1e-12);
    // The 3 deg glide path is the approach relative to the ship: with a_z = a_x tan(gamma) from the end
    // of the initial transition, the descent rate is (v_x - V_s) tan(gamma) relative to the sailing deck
    // (the earth-frame flight-path angle falls from ~2.9 to ~1.7 deg as the helicopter slows).
    for (double f : {0.0, 0.1, 0.5, 0.9, 1.0}) {
        const auto q = p.at(d.dt1 + f * d.dt2);
        const double gamma = std::atan2(q.velocity[2], q.velocity[0] - 5.0) / kDeg;
        EXPECT_NEAR(gamma, 3.0, 0.02) << "at " << f << " of the steady segment";
    }
}

TEST(ApproachProfile, sidestep_30_m_at_0_5_mps2_matches_table_7_4) {
    const ApproachProfile p;
    const auto& d = p.derived();
    EXPECT_NEAR(d.sidestep_max_speed, 1.936, 5e-4);  // 0.5 sqrt(15)
    EXPECT_NEAR(d.phase2_time, 23.24, 5e-3);          // 3 sqrt(60); the thesis prints 23.1
    double amax = 0, vmax = 0;
    for (double t = d.t_phase2_start; t <= d.t_phase2_end; t += 0.001) {
        const auto r = p.at(t);
        amax = std::max(amax, std::abs(r.acceleration[1]));
        vmax = std::max(vmax, r.velocity[1]);
    }
    EXPECT_NEAR(amax, 0.5, 1e-6);
    EXPECT_NEAR(vmax, 1.936, 1e-3);
    const auto e = p.at(d.t_phase2_end);
    const auto s = p.nominal_spot_position(d.t_phase2_end);
    EXPECT_NEAR(e.position[1], 30.0, 1e-9);
    EXPECT_NEAR(e.velocity[1], 0.0, 1e-12);
    EXPECT_NEAR(e.position[0], s[0], 1e-6);  // still alongside in x: over the spot
    EXPECT_NEAR(e.position[1], s[1], 1e-9);
    EXPECT_EQ(p.at(d.t_phase2_start + 1).phase, 2);
}

TEST(ApproachProfile, descent_matches_table_7_5_and_ends_on_the_deck) {
    const ApproachProfile p;
    const auto& d = p.derived();
    EXPECT_NEAR(d.descent_height, 12.8, 1e-9);  // 20 - 4.71 - 2.49
    EXPECT_NEAR(d.phase3_time, 12.8, 1e-9);
    EXPECT_NEAR(d.descent_max_acceleration, 0.491, 5e-4);
    const auto e = p.at(d.t_phase3_end);
    EXPECT_NEAR(e.velocity[2], 0.0, 1e-9);
    EXPECT_NEAR(-e.position[2], 4.71 + 2.49, 1e-9);
    EXPECT_EQ(p.at(d.t_phase3_end + 1).phase, 4);
    EXPECT_NEAR(p.at(d.t_phase3_start + 0.5 * d.phase3_time).velocity[2], 2.0, 1e-9);  // peak 2 v_zmean
    // Total: 131.43 + 5 + 23.24 + 15 + 12.8 s (holds are our CHOICE; the thesis's run is ~190 s).
    EXPECT_NEAR(d.t_phase3_end, 187.47, 0.01);
}

TEST(ApproachProfile, position_velocity_acceleration_are_continuous_and_consistent) {
    const ApproachProfile p;
    const double h = 1e-4;
    double worst_a = 0, worst_v = 0, worst_p = 0;
    for (double t = h; t < 200; t += 0.0137) {
        const auto a = p.at(t - h), b = p.at(t + h), c = p.at(t);
        for (std::size_t k = 0; k < 3; ++k) {
            worst_v = std::max(worst_v, std::abs((b.position[k] - a.position[k]) / (2 * h) - c.velocity[k]));
            worst_a = std::max(worst_a, std::abs((b.velocity[k] - a.velocity[k]) / (2 * h) - c.acceleration[k]));
            worst_p = std::max(worst_p, std::abs(b.acceleration[k] - a.acceleration[k]));
        }
    }
    EXPECT_LT(worst_v, 1e-6);  // velocity is the derivative of position everywhere
    EXPECT_LT(worst_a, 1e-4);  // acceleration of velocity (no jumps in velocity)
    EXPECT_LT(worst_p, 1e-3);  // acceleration has no jumps (all segments join smoothly)
}

TEST(ApproachProfile, follows_the_deck_from_phase_2_on) {
    const ApproachProfile p;
    const auto& d = p.derived();
    // The actual spot 3 m starboard, 1 m high, surging at +0.5 m/s relative to the nominal ship.
    auto spot = [&](double t) {
        auto s = p.nominal_spot_position(t);
        return std::array<double, 3>{s[0] + 0.5 * t, s[1] + 3.0, s[2] - 1.0};
    };
    const std::array<double, 3> sv = {5.5, 0.0, 0.0};
    const double t1 = 60.0;
    const auto a = follow_deck(p, t1, spot(t1), sv), n = p.at(t1);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(a.position[k], n.position[k]);  // phase I: nominal
        EXPECT_DOUBLE_EQ(a.velocity[k], n.velocity[k]);
    }
    const double t3 = d.t_phase3_start + 3.0;
    const auto b = follow_deck(p, t3, spot(t3), sv), m = p.at(t3);
    EXPECT_NEAR(b.position[0] - m.position[0], 0.5 * t3, 1e-9);
    EXPECT_NEAR(b.position[1] - m.position[1], 3.0, 1e-9);
    EXPECT_NEAR(b.position[2] - m.position[2], -1.0, 1e-9);
    EXPECT_NEAR(b.velocity[0] - m.velocity[0], 0.5, 1e-9);
    // The blend is consistent: velocity is the derivative of position through phase II.
    const double h = 1e-4;
    // (from 0.5 s on: w'' switches on at the end of phase I, a one-sided difference there is O(h))
    for (double t = d.t_phase1_end + 0.5; t < d.t_phase2_end; t += 0.5) {
        const auto lo = follow_deck(p, t - h, spot(t - h), sv), hi = follow_deck(p, t + h, spot(t + h), sv);
        const auto c = follow_deck(p, t, spot(t), sv);
        for (std::size_t k = 0; k < 3; ++k)
            EXPECT_NEAR((hi.position[k] - lo.position[k]) / (2 * h), c.velocity[k], 1e-5) << t;
    }
}

TEST(ApproachProfile, impossible_profiles_are_refused_naming_the_parameter) {
    ApproachParameters q;
    q.ship_speed = 45;
    EXPECT_THROW(
        {
            try {
                ApproachProfile p(q);
            } catch (const std::invalid_argument& e) {
                EXPECT_NE(std::string(e.what()).find("initial_speed"), std::string::npos);
                throw;
            }
        },
        std::invalid_argument);
    q = {};
    q.glide_path_angle = -20 * kDeg;  // 2957 m at 20 deg descends far more than 100 m
    EXPECT_THROW(ApproachProfile{q}, std::invalid_argument);
    q = {};
    q.gear_cg_height = 20;
    EXPECT_THROW(ApproachProfile{q}, std::invalid_argument);
}
