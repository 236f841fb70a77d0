#pragma once
// Six-degree-of-freedom motion of a ship at constant mean speed and heading in a seeded irregular
// sea, and the kinematics of a deck point (the helicopter landing spot). Defaults: Type 22 Batch 2
// frigate (type22_data.hpp) at 5 m/s heading north, sea state 5 (the thesis ship, Van Hoydonck 2006,
// with deck motion added as a project extension; model: /work/shared/notes/ship-motion.md section 6).
//
// Frames and signs (stated once here; tests in tests/unit/ship):
//  * Earth axes NED (x north, y east, z down), origin on the calm waterline; body axes FRD at the
//    CG (x forward, y starboard, z down); Euler 3-2-1 angles as in math/rotation.hpp:
//    roll phi > 0 starboard down, pitch theta > 0 bow up, heading psi > 0 bow east of north.
//  * Ship motions (surge, sway, heave UP, roll, pitch, yaw) are linear responses about the mean
//    path p_CG,0(t) = (initial_north + U t cos psi0, initial_east + U t sin psi0,
//    -cg_height_above_waterline); t is the absolute simulation time.
//    Surge/sway are rotated by psi0 into north/east; z_CG = -h_CG - heave.
//    Attitude: phi = roll, theta = pitch, psi = psi0 + yaw.
//  * Waves: wave_direction_from is the direction the waves COME FROM, clockwise from north
//    (meteorological, like wind): waves from the bow (wave_direction_from = ship_heading) are
//    head seas. Relative travel direction beta0 = wave_direction_from + 180 deg - ship_heading,
//    wrapped to (-180, 180] deg: 180 head, 0 following, +90 travelling to starboard.
//    Component j,m travels at beta0 + s mu_m, where s = -1 if sin(beta0) < 0 and +1 otherwise, so
//    the sea of a mirrored wave direction is the exact mirror image (same random numbers per bin).
//  * Landing spot r_b = (spot_x, spot_y, z_d) in body axes from the CG, with
//    z_d = -(spot_height_above_waterline - cg_height_above_waterline).
//    Position p = p_CG + R r_b; velocity v = v_CG + R (w x r_b);
//    acceleration a = a_CG + R (w_dot x r_b + w x (w x r_b)), w = body rates (p, q, r) from the
//    Euler rates, w_dot their exact time derivative (math::body_angular_acceleration).
//
// The motion is an explicit function of time (no continuous states): each DOF is
// eta_n(t) = sum Re{A H_n exp(i (omega_e t + eps))}, rates x i omega_e, accelerations x -omega_e^2.
#include <cstdint>
#include <vector>

#include "model/model.hpp"
#include "ship/type22_data.hpp"

namespace rotorsim::ship {

class ShipMotionModel final : public model::Model {
public:
    // ---- parameters (fixed: they shape the sea) ------------------------------------------------
    double ship_speed = 5.0;                 // m/s, mean speed through the water (thesis: 5 m/s, P)
    double ship_heading = 0.0;               // rad, mean heading psi0 (thesis: north, P)
    double initial_north = 0.0;              // m, mean CG position north at t = 0
    double initial_east = 0.0;               // m, mean CG position east at t = 0
    int sea_state = 5;                       // WMO code 0..9 (Bales N. Atlantic Hs, Tp); -1: use the two below
    double significant_wave_height = 3.25;   // m, Hs when sea_state = -1 (default = SS5, T)
    double peak_period = 9.7;                // s, Tp when sea_state = -1 (default = SS5, T)
    int spectrum = 0;                        // 0 Pierson-Moskowitz/Bretschneider, 1 JONSWAP
    double jonswap_gamma = 3.3;              // -, JONSWAP peak enhancement (P: DNV default)
    double wave_direction_from = 0.5235987755982988;  // rad (30 deg): waves from 30 deg off the
                                                      // starboard bow (E: a usual flight-ops heading)
    int seed = 1;                            // random seed of the phases and frequencies
    int frequency_count = 128;               // equal-energy strata per direction (E, note 7)
    int direction_count = 15;                // cos^2 direction bins over +-90 deg (E, note 7)
    bool long_crested = false;               // true: one direction, no spreading
    double spot_x = type22_batch2.spot_x;    // m, landing spot forward of the CG (E)
    double spot_y = type22_batch2.spot_y;    // m, landing spot to starboard of the CG (E)
    double spot_height_above_waterline = type22_batch2.deck_height_above_waterline;  // m (P)
    double hull_length = type22_batch2.length;
    double hull_beam = type22_batch2.beam;
    double hull_draught = type22_batch2.draught;
    double hull_block_coefficient = type22_batch2.block_coefficient;
    double roll_period = type22_batch2.roll_period;
    double roll_damping_ratio = type22_batch2.roll_damping_ratio;
    double roll_effective_slope = type22_batch2.roll_effective_slope;
    double yaw_factor = type22_batch2.yaw_factor;
    double cg_height_above_waterline = type22_batch2.cg_height_above_waterline;

    // ---- calculated parameters (set by initialize) ----------------------------------------------
    double used_significant_wave_height = 0.0;  // m, Hs actually used
    double used_peak_period = 0.0;              // s, Tp actually used (0 for a calm sea)
    double relative_wave_direction = 0.0;       // rad, beta0 (180 deg = head seas)
    double spot_z = 0.0;                        // m, landing spot body z from the CG (negative = above)
    int component_count = 0;                    // number of wave components
    double component_significant_wave_height = 0.0;   // m, 4 sqrt(sum 1/2 A^2)
    double expected_heave_rms = 0.0;                  // m, sqrt(sum 1/2 |A H3|^2)
    double expected_roll_rms = 0.0;                   // rad
    double expected_pitch_rms = 0.0;                  // rad
    double expected_deck_vertical_displacement_rms = 0.0;  // m, linear: heave + x pitch - y roll
    double expected_deck_vertical_velocity_rms = 0.0;      // m/s, the same times omega_e

    // ---- outputs ---------------------------------------------------------------------------------
    double spot_position_north = 0.0, spot_position_east = 0.0, spot_position_down = 0.0;        // m
    double spot_velocity_north = 0.0, spot_velocity_east = 0.0, spot_velocity_down = 0.0;        // m/s
    double spot_acceleration_north = 0.0, spot_acceleration_east = 0.0, spot_acceleration_down = 0.0;  // m/s2
    double deck_roll = 0.0, deck_pitch = 0.0, deck_heading = 0.0;                                // rad
    double deck_roll_rate = 0.0, deck_pitch_rate = 0.0, deck_heading_rate = 0.0;                 // rad/s, Euler rates
    double deck_body_rate_p = 0.0, deck_body_rate_q = 0.0, deck_body_rate_r = 0.0;               // rad/s
    double deck_body_acceleration_p = 0.0, deck_body_acceleration_q = 0.0, deck_body_acceleration_r = 0.0;  // rad/s2
    double cg_position_north = 0.0, cg_position_east = 0.0, cg_position_down = 0.0;              // m
    double ship_heave = 0.0;            // m, heave of the CG, positive up
    double wave_elevation_at_cg = 0.0;  // m, undisturbed wave elevation at the mean CG, positive up

    // ---- model interface ---------------------------------------------------------------------------
    void initialize(double start_time) override;
    void update_outputs(double t, std::span<const double> x) override;
    void archive(model::StateArchive& ar) override;

    // One wave component with its motion responses A H_n (n = surge..yaw), precomputed.
    struct ComponentTerm {
        double encounter_frequency;  // rad/s, signed
        double phase;                // rad
        double wave_amplitude;       // m
        double direction;            // rad, beta of this component relative to the ship
        double frequency;            // rad/s, absolute
        double re[6];                // Re{A H_n}
        double im[6];                // Im{A H_n}
    };
    const std::vector<ComponentTerm>& components() const { return terms_; }
    bool initialized() const { return initialized_; }

private:
    // What update_outputs needs, frozen at initialize (and archived).
    struct Frozen {
        double speed, heading, north0, east0, cg_height, spot_x, spot_y, spot_z;
    };
    void validate() const;

    bool initialized_ = false;
    Frozen frozen_{};
    std::vector<ComponentTerm> terms_;
};

}  // namespace rotorsim::ship
