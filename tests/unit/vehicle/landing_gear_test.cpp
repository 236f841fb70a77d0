// Landing gear against ground and moving deck: statics, friction law, frame handling, and a drop
// test against the closed-form spring-mass bounce (contact time pi sqrt(m/k), elastic rebound).
#include <gtest/gtest.h>

#include <cmath>

#include "math/rotation.hpp"
#include "model/model.hpp"
#include "vehicle/landing_gear.hpp"

using namespace rotorsim;
using namespace rotorsim::vehicle;

namespace {

LandingGear tricycle(double k, double c, double mu) {
    LandingGearParameters p;
    for (const Vec3& at : {Vec3(3.0, 0.0, 1.6), Vec3(-1.0, -1.2, 1.6), Vec3(-1.0, 1.2, 1.6)})
        p.points.push_back({at, k, c, mu});
    return LandingGear(p);
}

}  // namespace

TEST(LandingGear, level_airframe_at_rest_carries_k_times_depth_per_point_straight_up) {
    const double k = 2.0e5;
    const LandingGear gear = tricycle(k, 1.0e4, 0.5);
    AirframePose pose;
    pose.cg_position = Vec3(10.0, 5.0, -1.6 + 0.01);  // points 1 cm into the ground at altitude 0
    const ContactResult r = gear.loads(pose, DeckState::ground(0.0));
    EXPECT_EQ(r.points_in_contact, 3);
    EXPECT_NEAR(r.total_normal_force, 3 * k * 0.01, 1e-6);
    EXPECT_NEAR(r.loads.force.z(), -3 * k * 0.01, 1e-6);  // up is -z
    EXPECT_NEAR(r.loads.force.x(), 0.0, 1e-9);
    EXPECT_NEAR(r.loads.force.y(), 0.0, 1e-9);
    // Lateral symmetry: no roll moment; the nose wheel ahead of the cg with equal load pitches up.
    EXPECT_NEAR(r.loads.moment.x(), 0.0, 1e-6);
    EXPECT_NEAR(r.min_height, -0.01, 1e-12);
}

TEST(LandingGear, resting_on_a_deck_that_moves_with_it_gives_no_friction) {
    const LandingGear gear = tricycle(2.0e5, 1.0e4, 0.5);
    DeckState deck;
    deck.point = Vec3(0.0, 0.0, -4.71);
    deck.velocity = Vec3(5.0, 0.0, 0.0);  // the ship at 5 m/s north
    AirframePose pose;
    pose.cg_position = Vec3(0.0, 0.0, -4.71 - 1.6 + 0.005);
    pose.velocity = Vec3(5.0, 0.0, 0.0);  // heading north, moving with the deck
    const ContactResult r = gear.loads(pose, deck);
    EXPECT_NEAR(r.loads.force.x(), 0.0, 1e-9);
    EXPECT_NEAR(r.loads.force.y(), 0.0, 1e-9);
    EXPECT_NEAR(r.closing_speed, 0.0, 1e-12);
}

TEST(LandingGear, friction_opposes_slip_and_saturates_at_mu_times_normal_force) {
    const double mu = 0.4;
    const LandingGear gear = tricycle(2.0e5, 0.0, mu);
    AirframePose pose;
    pose.cg_position = Vec3(0.0, 0.0, -1.6 + 0.01);
    pose.velocity = Vec3(0.0, 1.0, 0.0);  // sliding to starboard at 1 m/s, 20x the slip speed
    const ContactResult r = gear.loads(pose, DeckState::ground(0.0));
    EXPECT_LT(r.loads.force.y(), 0.0);
    EXPECT_NEAR(-r.loads.force.y(), mu * r.total_normal_force * std::tanh(20.0), 1e-6);
    EXPECT_NEAR(r.loads.force.x(), 0.0, 1e-9);
}

TEST(LandingGear, normal_force_follows_a_tilted_deck) {
    const LandingGear gear = tricycle(2.0e5, 0.0, 0.0);
    DeckState deck;
    deck.attitude = math::dcm_body_to_earth({0.1, 0.0, 0.0});  // deck rolled 0.1 rad
    AirframePose pose;
    pose.body_to_earth = deck.attitude;  // airframe sitting level on the deck
    pose.cg_position = deck.attitude * Vec3(0.0, 0.0, -1.6 + 0.01);
    const ContactResult r = gear.loads(pose, deck);
    // In the airframe's own axes (aligned with the deck) the push is straight along -z.
    EXPECT_NEAR(r.loads.force.y(), 0.0, 1e-8);
    EXPECT_NEAR(r.loads.force.z(), -3 * 2.0e5 * 0.01, 1e-6);
}

TEST(LandingGear, never_pulls_when_separating) {
    const LandingGear gear = tricycle(2.0e5, 5.0e4, 0.5);
    AirframePose pose;
    pose.cg_position = Vec3(0.0, 0.0, -1.6 + 0.001);
    pose.velocity = Vec3(0.0, 0.0, -2.0);  // climbing away fast: damping would pull
    const ContactResult r = gear.loads(pose, DeckState::ground(0.0));
    EXPECT_EQ(r.total_normal_force, 0.0);
    EXPECT_EQ(r.loads.force.norm(), 0.0);
}

TEST(LandingGear, undamped_drop_bounces_like_a_spring_mass_system) {
    // A level airframe falls onto three undamped springs: while in contact it is a mass on a
    // spring of stiffness 3k, so the contact lasts half a period, pi sqrt(m / 3k), and it leaves
    // at its impact speed (energy conserved). Gravity is left out so the closed form is exact.
    const double m = 5805.0, k = 2.0e5, v0 = 1.5;
    const LandingGear gear = tricycle(k, 0.0, 0.0);
    AirframePose pose;
    pose.cg_position = Vec3(0.0, 0.0, -1.6 - 0.05);
    double w = v0, t = 0.0, t_in = -1, t_out = -1;
    const double dt = 1e-5;
    auto accel = [&](double z, double wz) {
        pose.cg_position.z() = z;
        pose.velocity.z() = wz;
        return gear.loads(pose, DeckState::ground(0.0)).loads.force.z() / m;
    };
    double z = pose.cg_position.z();
    while (t < 2.0 && t_out < 0) {
        // RK4 on (z, w)
        const double k1z = w, k1w = accel(z, w);
        const double k2z = w + 0.5 * dt * k1w, k2w = accel(z + 0.5 * dt * k1z, w + 0.5 * dt * k1w);
        const double k3z = w + 0.5 * dt * k2w, k3w = accel(z + 0.5 * dt * k2z, w + 0.5 * dt * k2w);
        const double k4z = w + dt * k3w, k4w = accel(z + dt * k3z, w + dt * k3w);
        const double z_new = z + dt / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
        w += dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
        if (t_in < 0 && z_new > -1.6) t_in = t + (-1.6 - z) / (z_new - z) * dt;
        if (t_in >= 0 && t_out < 0 && z_new < -1.6 && w < 0) t_out = t + (z + 1.6) / (z - z_new) * dt;
        z = z_new;
        t += dt;
    }
    ASSERT_GT(t_out, 0);
    const double expected = M_PI * std::sqrt(m / (3 * k));
    EXPECT_NEAR(t_out - t_in, expected, 1e-4);  // dt = 1e-5 s, crossing interpolated linearly
    EXPECT_NEAR(w, -v0, 1e-4 * v0);
}

TEST(LandingGear, rejects_non_physical_parameters_naming_them) {
    LandingGearParameters p;
    p.points.push_back({Vec3(0, 0, 1), -1.0, 0.0, 0.0});
    try {
        LandingGear(p).validate();
        FAIL();
    } catch (const model::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("stiffness"), std::string::npos);
    }
}
