#pragma once
// Landing gear against a moving deck (or the ground): each contact point (a wheel or a skid end)
// is a spring-damper normal to the deck with regularised Coulomb friction in the deck plane.
//
// Frames as everywhere (src/math/rotation.hpp): earth NED, body FRD at the cg, contact points
// given from the airframe reference point O like every component (helicopter-model-spec.md §1.2).
// The deck is a plane through a reference point (the landing spot), with the deck's attitude;
// its z axis is the deck's "down" normal. The ground is the deck at rest with zero attitude.
//
// Use: fill DeckState each evaluation (from the ship, or `DeckState::ground(altitude)`), then
// `LandingGear::loads(...)` gives the contact Loads at the cg (body axes) and per-point detail.
// The plane is unbounded: a point beyond the deck edge still finds the deck plane (the model
// does not know the deck's size; a scenario checks the touchdown position separately).
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "vehicle/airframe_loads.hpp"

namespace rotorsim::vehicle {

struct ContactPoint {
    Vec3 position = Vec3::Zero();  // from the reference point O, body axes, m
    double stiffness = 0.0;        // N/m along the deck normal
    double damping = 0.0;          // N s/m along the deck normal
    double friction = 0.0;         // Coulomb coefficient in the deck plane
};

struct LandingGearParameters {
    std::vector<ContactPoint> points;
    // Slip speed below which friction grows linearly (regularised Coulomb, keeps the ODE smooth
    // at rest); 0.05 m/s holds a helicopter on a 10 deg slope with less than 1 mm/s creep.
    double friction_slip_speed = 0.05;  // m/s
};

// The deck at one instant: a point of it, its velocity, attitude and angular velocity.
struct DeckState {
    Vec3 point = Vec3::Zero();      // landing spot, earth axes, m
    Vec3 velocity = Vec3::Zero();   // velocity of the landing spot, earth axes, m/s
    Eigen::Matrix3d attitude = Eigen::Matrix3d::Identity();  // deck body -> earth (C_ED)
    Vec3 angular_velocity = Vec3::Zero();  // deck angular velocity, earth axes, rad/s

    static DeckState ground(double altitude) {
        DeckState d;
        d.point = Vec3(0.0, 0.0, -altitude);
        return d;
    }
};

// The airframe's pose and motion in earth axes, as the gear needs it.
struct AirframePose {
    Vec3 cg_position = Vec3::Zero();  // earth axes, m
    Eigen::Matrix3d body_to_earth = Eigen::Matrix3d::Identity();  // C_EB
    Vec3 velocity = Vec3::Zero();     // inertial velocity of the cg, body axes (u, v, w)
    Vec3 omega = Vec3::Zero();        // body rates (p, q, r)
    Vec3 cg = Vec3::Zero();           // r_cg from O, body axes
};

struct ContactResult {
    Loads loads;                     // total contact loads at the cg, body axes
    double total_normal_force = 0;   // sum of the normal forces, N (>= 0)
    int points_in_contact = 0;
    // Sink rate of the airframe relative to the deck, along the deck normal (positive = closing),
    // at the lowest contact point: what a touchdown is judged by.
    double closing_speed = 0;        // m/s
    double min_height = 0;           // lowest contact point above the deck, m (negative = compressed)
};

class LandingGear {
public:
    explicit LandingGear(LandingGearParameters p);
    // Throws model::ModelError for a non-physical parameter (negative stiffness, damping,
    // friction or slip speed).
    void validate() const;
    ContactResult loads(const AirframePose& pose, const DeckState& deck) const;
    const LandingGearParameters& parameters() const { return p_; }

private:
    LandingGearParameters p_;
};

}  // namespace rotorsim::vehicle
