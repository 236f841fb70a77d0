// ShipMotionModel: calm-sea straight line, kinematic consistency, repeatability, symmetry,
// parameter validation and state archiving.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "math/rotation.hpp"
#include "ship/ship_motion_model.hpp"
#include "test_angles.hpp"

using namespace rotorsim::ship;
using rotorsim::model::ModelError;
namespace {
using rotorsim::test::kDeg;

struct Sample {
    Eigen::Vector3d p, v, a, att, euler_rate, w, wdot;
};
Sample sample(ShipMotionModel& m, double t) {
    m.update_outputs(t, {});
    return {{m.spot_position_north, m.spot_position_east, m.spot_position_down},
            {m.spot_velocity_north, m.spot_velocity_east, m.spot_velocity_down},
            {m.spot_acceleration_north, m.spot_acceleration_east, m.spot_acceleration_down},
            {m.deck_roll, m.deck_pitch, m.deck_heading},
            {m.deck_roll_rate, m.deck_pitch_rate, m.deck_heading_rate},
            {m.deck_body_rate_p, m.deck_body_rate_q, m.deck_body_rate_r},
            {m.deck_body_acceleration_p, m.deck_body_acceleration_q, m.deck_body_acceleration_r}};
}
}  // namespace

// Sea state 0: no wave components, so the deck is flat and moves on a straight line exactly:
// attitude (0, 0, psi0), all rates and accelerations exactly 0, velocity exactly U along psi0,
// height exactly constant at the deck height 4.71 m above the waterline, and horizontal position
// = initial position + U t (cos psi0, sin psi0) + the spot offset rotated by psi0.
TEST(ShipMotionModel, calm_sea_gives_a_flat_deck_on_an_exact_straight_line) {
    ShipMotionModel m;
    m.sea_state = 0;
    m.ship_heading = 30 * kDeg;
    m.initial_north = 2300.0;  // thesis: ship starts 2300 m ahead, 30 m to the right
    m.initial_east = 30.0;
    m.initialize(0.0);
    EXPECT_EQ(m.component_count, 0);
    EXPECT_EQ(m.expected_heave_rms, 0.0);
    const double c = std::cos(m.ship_heading), s = std::sin(m.ship_heading), u = m.ship_speed;
    const Sample s0 = sample(m, 0.0);
    for (double t : {0.0, 0.05, 1.0, 17.3, 100.0, 3600.0}) {
        const Sample x = sample(m, t);
        EXPECT_EQ(x.att.x(), 0.0);
        EXPECT_EQ(x.att.y(), 0.0);
        EXPECT_EQ(x.att.z(), m.ship_heading);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(x.a[i], 0.0);
            EXPECT_EQ(x.euler_rate[i], 0.0);
            EXPECT_EQ(x.w[i], 0.0);
            EXPECT_EQ(x.wdot[i], 0.0);
        }
        EXPECT_EQ(x.v.x(), u * c);
        EXPECT_EQ(x.v.y(), u * s);
        EXPECT_EQ(x.v.z(), 0.0);
        EXPECT_EQ(x.p.z(), s0.p.z());
        EXPECT_NEAR(x.p.z(), -4.71, 1e-14);
        const double n = 2300.0 + u * t * c + (m.spot_x * c - m.spot_y * s);
        const double e = 30.0 + u * t * s + (m.spot_x * s + m.spot_y * c);
        EXPECT_NEAR(x.p.x(), n, 1e-9);
        EXPECT_NEAR(x.p.y(), e, 1e-9);
        EXPECT_EQ(m.ship_heave, 0.0);
        EXPECT_EQ(m.wave_elevation_at_cg, 0.0);
    }
    // The same with Hs = 0 given directly.
    m.sea_state = -1;
    m.significant_wave_height = 0.0;
    m.initialize(0.0);
    EXPECT_EQ(m.component_count, 0);
}

// Second method for the kinematics: central differences of the model's own position and attitude
// outputs (h = 1e-3 s; truncation h^2/6 |x'''| < 1e-6 for amplitudes ~1 m and omega_e ~ 1 rad/s;
// rounding 1e-16 x 5e3 m / 1e-3 s = 5e-10). Checks velocity, acceleration (with the angular
// acceleration and centripetal terms), Euler rates, body rates (dR/dt = R [w x]) and angular
// acceleration in SS6 beam-quartering seas, where all six motions are large.
TEST(ShipMotionModel, velocity_and_acceleration_agree_with_central_differences_of_position) {
    ShipMotionModel m;
    m.sea_state = 6;
    m.ship_heading = 45 * kDeg;
    m.wave_direction_from = 135 * kDeg;
    m.spot_y = 3.0;
    m.initialize(0.0);
    const double h = 1e-3;
    for (double t : {10.0, 123.4, 987.6}) {
        const Sample xm = sample(m, t - h), x0 = sample(m, t), xp = sample(m, t + h);
        const Eigen::Vector3d v_fd = (xp.p - xm.p) / (2 * h);
        const Eigen::Vector3d a_fd = (xp.v - xm.v) / (2 * h);
        const Eigen::Vector3d a_fd2 = (xp.p - 2 * x0.p + xm.p) / (h * h);
        EXPECT_LT((x0.v - v_fd).norm(), 1e-5) << t;
        EXPECT_LT((x0.a - a_fd).norm(), 1e-5) << t;
        EXPECT_LT((x0.a - a_fd2).norm(), 2e-3) << t;  // second difference: rounding 1e-16 * 5e3 / 1e-6
        EXPECT_LT((x0.euler_rate - (xp.att - xm.att) / (2 * h)).norm(), 1e-7) << t;
        EXPECT_LT((x0.wdot - (xp.w - xm.w) / (2 * h)).norm(), 1e-7) << t;
        using rotorsim::math::dcm_body_to_earth;
        auto dcm = [](const Eigen::Vector3d& a) { return dcm_body_to_earth({a.x(), a.y(), a.z()}); };
        const Eigen::Matrix3d rdot = (dcm(xp.att) - dcm(xm.att)) / (2 * h);
        EXPECT_LT((rdot - dcm(x0.att) * rotorsim::math::skew(x0.w)).norm(), 1e-7) << t;
        EXPECT_GT(x0.a.norm(), 0.1);  // the motion is not trivial
    }
}

// Small-angle check of the deck vertical position (note 6.5): up = heave + x_d theta - y_d phi
// (with the static deck height), to second order in the angles.
TEST(ShipMotionModel, deck_height_follows_heave_pitch_lever_arm_to_first_order) {
    ShipMotionModel m;
    m.spot_y = 4.0;
    m.initialize(0.0);
    for (double t : {3.0, 50.0, 200.0}) {
        m.update_outputs(t, {});
        const double up = -m.spot_position_down - 4.71;
        const double lin = m.ship_heave + m.spot_x * m.deck_pitch - m.spot_y * m.deck_roll;
        const double r = std::hypot(m.spot_x, m.spot_y, m.spot_z);
        const double ang2 = m.deck_roll * m.deck_roll + m.deck_pitch * m.deck_pitch;
        EXPECT_NEAR(up, lin, r * ang2 + 1e-12) << t;
    }
}

TEST(ShipMotionModel, same_seed_repeats_exactly_and_another_seed_differs) {
    ShipMotionModel a, b, c;
    c.seed = 2;
    a.initialize(0.0);
    b.initialize(0.0);
    c.initialize(0.0);
    int differ = 0;
    for (double t = 0; t < 100; t += 7.1) {
        a.update_outputs(t, {});
        b.update_outputs(t, {});
        c.update_outputs(t, {});
        EXPECT_EQ(a.spot_position_down, b.spot_position_down);
        EXPECT_EQ(a.deck_roll, b.deck_roll);
        EXPECT_EQ(a.spot_acceleration_east, b.spot_acceleration_east);
        differ += a.spot_position_down != c.spot_position_down;
    }
    EXPECT_EQ(differ, 15);
    EXPECT_NE(a.expected_roll_rms, c.expected_roll_rms);
}

// Mirror: waves from 30 deg to starboard vs 30 deg to port of the bow (heading north, spot on the
// centreline). Heave, pitch, surge (north) and the deck height are unchanged; roll, yaw and the
// lateral (east) motion change sign. Tolerance 1e-12: the two seas are exact mirror images
// component by component (see the header), only rounding of the sums differs.
TEST(ShipMotionModel, mirrored_wave_direction_flips_roll_and_sway_and_keeps_heave) {
    ShipMotionModel a, b;
    a.wave_direction_from = 30 * kDeg;
    b.wave_direction_from = -30 * kDeg;
    a.initialize(0.0);
    b.initialize(0.0);
    EXPECT_NEAR(a.relative_wave_direction, -b.relative_wave_direction, 1e-15);
    EXPECT_NEAR(a.expected_roll_rms, b.expected_roll_rms, 1e-15);
    for (double t : {0.0, 12.5, 77.7, 400.0}) {
        a.update_outputs(t, {});
        b.update_outputs(t, {});
        EXPECT_NEAR(a.ship_heave, b.ship_heave, 1e-12);
        EXPECT_NEAR(a.deck_pitch, b.deck_pitch, 1e-12);
        EXPECT_NEAR(a.spot_position_down, b.spot_position_down, 1e-12);
        EXPECT_NEAR(a.spot_position_north, b.spot_position_north, 1e-12);
        EXPECT_NEAR(a.deck_roll, -b.deck_roll, 1e-12);
        EXPECT_NEAR(a.deck_heading, -b.deck_heading, 1e-12);
        EXPECT_NEAR(a.spot_position_east, -b.spot_position_east, 1e-12);
        EXPECT_NEAR(a.cg_position_east, -b.cg_position_east, 1e-12);
        EXPECT_GT(std::abs(a.deck_roll), 1e-4);
    }
}

// Head seas from the bow (wave_direction_from = heading) are beta0 = 180 deg; from astern 0.
TEST(ShipMotionModel, wave_direction_from_the_bow_is_head_seas) {
    ShipMotionModel m;
    m.ship_heading = 100 * kDeg;
    m.wave_direction_from = 100 * kDeg;
    m.initialize(0.0);
    EXPECT_NEAR(std::abs(m.relative_wave_direction), std::numbers::pi, 1e-12);
    m.wave_direction_from = 280 * kDeg;
    m.initialize(0.0);
    EXPECT_NEAR(m.relative_wave_direction, 0.0, 1e-12);
    m.wave_direction_from = 10 * kDeg;  // waves from 90 deg to port: travelling to starboard
    m.initialize(0.0);
    EXPECT_NEAR(m.relative_wave_direction, 90 * kDeg, 1e-12);
}

namespace {
std::string error_of(void (*set)(ShipMotionModel&)) {
    ShipMotionModel m;
    set(m);
    try {
        m.initialize(0.0);
    } catch (const ModelError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST(ShipMotionModel, non_physical_parameters_are_rejected_by_name) {
    EXPECT_EQ(error_of([](ShipMotionModel& m) { m.sea_state = -1; m.significant_wave_height = -1; }),
              "ShipMotion: parameter significant_wave_height = -1 must be >= 0");
    EXPECT_EQ(error_of([](ShipMotionModel& m) { m.ship_speed = -2; }), "ShipMotion: parameter ship_speed = -2 must be >= 0");
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.sea_state = 10; }).find("parameter sea_state = 10"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.peak_period = 0; }).find("parameter peak_period = 0 must be > 0"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.spectrum = 2; }).find("parameter spectrum = 2"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.frequency_count = 0; }).find("parameter frequency_count = 0"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.direction_count = 0; }).find("parameter direction_count = 0"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.roll_damping_ratio = 0; }).find("parameter roll_damping_ratio = 0"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.hull_block_coefficient = 1.5; }).find("parameter hull_block_coefficient = 1.5"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.hull_draught = 0; }).find("parameter hull_draught = 0"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.jonswap_gamma = 0.5; }).find("parameter jonswap_gamma = 0.5"), std::string::npos);
    EXPECT_NE(error_of([](ShipMotionModel& m) { m.ship_heading = std::nan(""); }).find("parameter ship_heading"), std::string::npos);
    EXPECT_EQ(error_of([](ShipMotionModel&) {}), "no error");
}

// FMU state: an instance restored from an archive continues bit-for-bit, even if its own
// parameters differ (everything update_outputs needs is in the archive).
TEST(ShipMotionModel, restored_archive_continues_bit_for_bit) {
    ShipMotionModel a;
    a.initialize(0.0);
    a.update_outputs(42.0, {});
    rotorsim::model::StateArchive save;
    a.archive(save);
    ShipMotionModel b;
    b.seed = 77;
    b.sea_state = 2;
    rotorsim::model::StateArchive load(save.bytes().data(), save.bytes().size());
    b.archive(load);
    EXPECT_EQ(load.remaining(), 0u);
    EXPECT_EQ(b.expected_roll_rms, a.expected_roll_rms);
    for (double t : {42.05, 42.1, 99.0}) {
        a.update_outputs(t, {});
        b.update_outputs(t, {});
        EXPECT_EQ(a.spot_position_down, b.spot_position_down);
        EXPECT_EQ(a.spot_acceleration_north, b.spot_acceleration_north);
        EXPECT_EQ(a.deck_body_rate_r, b.deck_body_rate_r);
    }
}
