#pragma once
// The three-phase ship-approach reference of the thesis (Van Hoydonck 2006, section 7.3; digest
// seed-000 section 12.4, numbers re-derived in seed-000-corrections section 5):
//   I   closure to the ship: decelerating approach on a constant glide path (7.17)-(7.27),
//   II  lateral repositioning: a sidestep of the lateral offset at the ship's speed (7.28)-(7.31),
//   III vertical descent to touchdown (7.32), a_z = a_zmax sin(2 pi t / dt_III).
// Hold periods (station keeping) may separate the phases; the thesis's run lasts ~190 s against
// 167 s of phases, so holds exist but their lengths are not given (our defaults are a CHOICE).
//
// Every acceleration segment has the form a(tau) = c0 + c1 cos(w tau) + s1 sin(w tau), which is
// integrated in closed form, so velocity and position are exact and continuous everywhere.
//
// Frame: earth NED, origin at the helicopter's start position (the helicopter starts at north =
// east = 0, height H0 above the water, i.e. down = -H0). The ship (its landing spot) starts
// initial_separation ahead (north, along the ship heading) and initial_lateral_offset to the
// right, and sails at ship_speed along ship_heading. The profile is nominally flown in a frame
// sailing with the ship: DeckFollowing (below) makes the references follow the actual deck.
#include <array>
#include <string>
#include <vector>

namespace rotorsim::pilot {

struct ApproachParameters {
    // Table 7.2 (reconstructed, confirmed by a_z2 = 0.0168 m/s^2).
    double initial_speed = 40.0;          // V0, m/s
    double initial_height = 120.0;        // H0, m above the water
    double ship_speed = 5.0;              // V_s, m/s
    double ship_heading = 0.0;            // rad (0 = north; the thesis flies and sails north)
    double initial_separation = 2300.0;   // dX0, m, ship ahead of the helicopter at t = 0
    double initial_lateral_offset = 30.0; // m, ship to the right at t = 0; also the sidestep dy (Table 7.4)
    double glide_path_angle = -3.0 * 3.14159265358979323846 / 180.0;  // gamma_d, rad
    double final_height = 20.0;           // H_d, m above the water at the end of phase I
    // Table 7.4.
    double sidestep_acceleration = 0.5;   // a_ymax, m/s^2
    // Table 7.5 and its footnote: h3 = final_height - deck_height - gear_cg_height + touchdown_overshoot
    // (thesis: 20 - 4.71 - 2.49 + 0 = 12.8 m).
    double descent_mean_speed = 1.0;      // v_zmean, m/s
    double deck_height = 4.71;            // m, flight deck above the waterline (Type 22, Booij 2005)
    double gear_cg_height = 2.49;         // m, cg above the wheels (thesis footnote, 20 - 4.71 - 12.8)
    double touchdown_overshoot = 0.0;     // m, the descent aims this far below the deck (CHOICE; the
                                          // thesis's profile reaches the deck with zero speed)
    // Hold (station-keeping) periods, s (CHOICE, see above).
    double hold_after_approach = 5.0;     // between phase I and phase II, alongside the ship
    double hold_before_descent = 15.0;    // between phase II and phase III, above the deck
};

// One acceleration segment a(tau) = c0 + c1 cos(w tau) + s1 sin(w tau), tau = t - start.
struct Segment {
    double start = 0, duration = 0;
    double c0 = 0, c1 = 0, s1 = 0, w = 0;
    double v0 = 0, x0 = 0;  // velocity and position at the start (filled by Axis::finish)
};

// Piecewise acceleration of one axis, integrated in closed form. Before the first segment and
// after the last the acceleration is zero (constant velocity).
class Axis {
public:
    Axis() = default;
    Axis(double v_start, double x_start) : v_start_(v_start), x_start_(x_start) {}
    // Segments must be appended in time order without gaps (a gap is a zero-acceleration segment).
    void add(double duration, double c0, double c1, double s1, double w);
    void hold(double duration) { add(duration, 0, 0, 0, 0); }
    double end_time() const { return segments_.empty() ? 0.0 : segments_.back().start + segments_.back().duration; }
    // acceleration, velocity, position at t
    std::array<double, 3> at(double t) const;

private:
    std::vector<Segment> segments_;
    double v_start_ = 0, x_start_ = 0;
};

// Derived quantities (Table 7.3 and the closed forms of phases II and III).
struct ApproachDerived {
    double phase1_time = 0;          // t_I = 2 dX0 / (V0 - V_s)   (7.22)
    double distance = 0;             // X_end = dX0 (V0 + V_s)/(V0 - V_s)   (7.23)
    double transition_fraction = 0;  // c_t, solved from (7.26)-(7.27)
    double dt1 = 0, dt2 = 0, dt3 = 0;
    double ax2 = 0;                  // (7.24), m/s^2 (negative: deceleration)
    double az1 = 0, az2 = 0;         // (7.25) and from (7.26): az1 = 2 az2 (1 - 1.25 c_t)/c_t
    double sidestep_segment = 0;     // dt = sqrt(dy / a_ymax)   (7.31)
    double sidestep_max_speed = 0;   // 0.5 sqrt(a_ymax dy)      (7.30)
    double phase2_time = 0;          // 3 dt
    double descent_height = 0;       // h3
    double phase3_time = 0;          // h3 / v_zmean
    double descent_max_acceleration = 0;  // 2 pi v_zmean^2 / h3
    // Phase boundaries (absolute times from the start of the approach).
    double t_phase1_end = 0, t_phase2_start = 0, t_phase2_end = 0, t_phase3_start = 0, t_phase3_end = 0;
};

struct ReferenceSample {
    int phase = 1;                   // 1, 2, 3 (holds count as the following phase: 2 during the
                                     // hold after I, 3 during the hold before the descent), 4 after
    std::array<double, 3> position{};      // NED, m
    std::array<double, 3> velocity{};      // NED, m/s
    std::array<double, 3> acceleration{};  // NED, m/s^2
    double heading = 0, heading_rate = 0;  // rad, rad/s
};

class ApproachProfile {
public:
    // Throws std::invalid_argument naming the parameter for impossible profiles.
    explicit ApproachProfile(const ApproachParameters& p = {});
    const ApproachParameters& parameters() const { return p_; }
    const ApproachDerived& derived() const { return d_; }
    // The nominal helicopter reference (earth NED), and the nominal landing spot it is defined against.
    ReferenceSample at(double t) const;
    std::array<double, 3> nominal_spot_position(double t) const;
    std::array<double, 3> nominal_spot_velocity() const;

private:
    ApproachParameters p_;
    ApproachDerived d_;
    Axis along_, across_, down_;  // ship-heading axes: along track, to the right, down
};

// Relative-to-deck references: the nominal profile plus w(t) (spot - nominal spot), where w rises
// smoothly from 0 to 1 over phase II (w = 0 in phase I: the far-away ship's wave motion is not
// followed; w = 1 from the end of the sidestep: station keeping and descent follow the deck).
ReferenceSample follow_deck(const ApproachProfile& profile, double t, const std::array<double, 3>& spot_position,
                            const std::array<double, 3>& spot_velocity);

}  // namespace rotorsim::pilot
