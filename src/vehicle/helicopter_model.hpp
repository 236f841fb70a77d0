#pragma once
// The blade-element helicopter (thesis "Helix"; helicopter-model-spec.md) as one explicit ODE
// model: rigid body + main rotor (blade elements, multiblade flapping, Pitt-Peters inflow) + tail
// rotor + stabiliser + fin + fuselage + landing gear against a moving deck or the ground.
//
// State vector layout (state_names() gives the names):
//   [0, 13)            rigid body: u v w p q r eta0..eta3 x_E y_E z_E  (RigidBody)
//   [13, 13 + n_mr)    main rotor: psi1 beta0 beta1s beta1c beta0_dot beta1s_dot beta1c_dot
//                      lambda0 [lambda1s lambda1c]                     (MainRotor, R frame)
//   [13 + n_mr]        tail-rotor inflow lambda_T                      (TailRotor)
// Parameters, inputs and outputs are the public members below (SI, radians); the FMU bindings and
// the analysis tools address them directly. Defaults come from the vehicle data file
// (src/vehicle/data/<vehicle>.toml); `initialize()` validates them and builds the components.
// Integration: fixed-step (fixed_step() = one azimuth step, 2 pi / (Omega azimuth_steps)), so
// the rotor sees the same azimuth grid in every run (the 4/rev content is resolved, not averaged).
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "airframe/fuselage.hpp"
#include "airframe/lifting_surface.hpp"
#include "airframe/tail_rotor.hpp"
#include "model/model.hpp"
#include "rotor/main_rotor.hpp"
#include "vehicle/landing_gear.hpp"
#include "vehicle/rigid_body.hpp"

namespace rotorsim::vehicle {

class DataTable;

// Everything a vehicle data file describes.
struct HelicopterConfiguration {
    std::string name;
    MassProperties mass;
    Vec3 cg = Vec3::Zero();
    rotor::MainRotorParameters main_rotor;
    airframe::TailRotorParameters tail_rotor;
    airframe::LiftingSurfaceParameters stabiliser;
    airframe::LiftingSurfaceParameters fin;
    airframe::FuselageParameters fuselage;
    LandingGearParameters landing_gear;
};

// Reads a configuration from a data table (throws model::ModelError naming file and key).
HelicopterConfiguration read_configuration(const DataTable& data);
// The built-in configuration of "puma" or "bo105".
HelicopterConfiguration builtin_configuration(const std::string& vehicle);

// Which surface the landing gear touches.
enum class ContactMode : int { none = 0, ground = 1, deck = 2 };

class HelicopterModel : public model::Model {
public:
    explicit HelicopterModel(HelicopterConfiguration configuration);

    // ---- parameters ------------------------------------------------------------------------
    double mass, ixx, iyy, izz, ixz;            // kg, kg m^2
    double cg_x, cg_y, cg_z;                    // m, cg from the reference point O, body axes
    int inflow_model;                           // 0 Pitt-Peters nonuniform, 1 uniform, 2 quasi-dynamic uniform
    int segments;                               // blade segments
    int azimuth_steps = 200;                    // integration steps per rotor revolution
    double initial_u = 0, initial_v = 0, initial_w = 0;        // m/s, body axes
    double initial_p = 0, initial_q = 0, initial_r = 0;        // rad/s
    double initial_roll = 0, initial_pitch = 0, initial_heading = 0;  // rad
    double initial_north = 0, initial_east = 0, initial_altitude = 100;  // m
    int contact_mode = static_cast<int>(ContactMode::ground);
    double ground_altitude = 0.0;               // m, ground plane for contact_mode = ground

    // ---- inputs ----------------------------------------------------------------------------
    double collective = 0, longitudinal_cyclic = 0, lateral_cyclic = 0, tail_collective = 0;  // rad, R frame
    double wind_north = 0, wind_east = 0, wind_down = 0;       // m/s, earth axes
    double deck_north = 0, deck_east = 0, deck_down = 0;       // landing spot, earth axes, m
    double deck_velocity_north = 0, deck_velocity_east = 0, deck_velocity_down = 0;  // m/s
    double deck_roll = 0, deck_pitch = 0, deck_heading = 0;    // rad
    double deck_rate_p = 0, deck_rate_q = 0, deck_rate_r = 0;  // deck body rates, rad/s

    // ---- outputs ---------------------------------------------------------------------------
    double north = 0, east = 0, down = 0, altitude = 0;        // m
    double u = 0, v = 0, w = 0;                                // m/s, body axes, inertial
    double velocity_north = 0, velocity_east = 0, velocity_down = 0;  // m/s
    double p = 0, q = 0, r = 0;                                // rad/s
    double roll = 0, pitch = 0, heading = 0;                   // rad, Euler 3-2-1
    double roll_rate = 0, pitch_rate = 0, heading_rate = 0;    // rad/s, Euler rates
    double u_dot = 0, v_dot = 0, w_dot = 0;                    // m/s^2, body-axis velocity derivatives
    double specific_force_x = 0, specific_force_y = 0, specific_force_z = 0;  // m/s^2 at the cg
    double airspeed = 0, sideslip = 0, angle_of_attack = 0;    // m/s, rad, rad
    double rotor_azimuth = 0;                                  // psi1 wrapped to [0, 2 pi), rad
    double beta0 = 0, beta1s = 0, beta1c = 0;                  // rad, R frame
    double lambda0 = 0, lambda1s = 0, lambda1c = 0, lambda_tail = 0;
    double disc_tilt_forward = 0, disc_tilt_starboard = 0;     // rad, relative to the shaft
    double main_rotor_thrust = 0, main_rotor_torque = 0, main_rotor_power = 0;  // N, N m, W
    double thrust_coefficient = 0;
    double tail_rotor_thrust = 0;                              // N along n_T
    double contact_force = 0;                                  // total normal force, N
    double gear_height = 0;                                    // lowest contact point above the surface, m
    double gear_closing_speed = 0;                             // m/s toward the surface at that point
    int contact_points = 0;
    bool tail_rotor_vortex_ring = false;
    bool pitt_peters_outside_range = false;

    // ---- model interface -------------------------------------------------------------------
    void initialize(double start_time) override;
    std::size_t state_size() const override;
    void initial_state(std::span<double> x) const override;
    void derivatives(double t, std::span<const double> x, std::span<double> xdot) const override;
    void update_outputs(double t, std::span<const double> x) override;
    void end_of_step(double t0, double t1, std::span<double> x) override;
    double fixed_step() const override;

    std::vector<std::string> state_names() const;
    const HelicopterConfiguration& configuration() const { return base_; }
    static constexpr std::size_t kRotorOffset = RigidBody::state_size;
    std::size_t tail_inflow_index() const { return kRotorOffset + main_rotor_->state_count(); }

    // Everything one derivative evaluation computes, for outputs, trim and tests.
    struct Evaluation {
        AirframeState air;
        rotor::MainRotorLoads main_rotor;
        airframe::TailRotorOutput tail_rotor;
        Loads stabiliser, fin, fuselage;
        ContactResult contact;
        Loads total;  // everything but gravity, at the cg, body axes
    };
    Evaluation evaluate(std::span<const double> x, std::span<double> xdot) const;

private:
    DeckState deck_state() const;
    HelicopterConfiguration base_;
    HelicopterConfiguration active_;  // base_ with the parameters applied
    std::unique_ptr<RigidBody> body_;
    std::unique_ptr<rotor::MainRotor> main_rotor_;
    std::unique_ptr<airframe::TailRotor> tail_rotor_;
    std::unique_ptr<airframe::LiftingSurface> stabiliser_, fin_;
    std::unique_ptr<airframe::Fuselage> fuselage_;
    std::unique_ptr<LandingGear> gear_;
};

}  // namespace rotorsim::vehicle
