#include "vehicle/helicopter_model.hpp"

#include <cmath>
#include <numbers>

#include "math/atmosphere.hpp"
#include "math/quaternion.hpp"
#include "math/rotation.hpp"

namespace rotorsim::vehicle {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

rotor::InflowModel inflow_from_index(int i) {
    switch (i) {
        case 0: return rotor::InflowModel::pitt_peters_nonuniform;
        case 1: return rotor::InflowModel::pitt_peters_uniform;
        case 2: return rotor::InflowModel::quasi_dynamic_uniform;
    }
    throw model::ModelError("parameter inflow_model = " + std::to_string(i) +
                            " must be 0 (Pitt-Peters nonuniform), 1 (uniform) or 2 (quasi-dynamic uniform)");
}
int inflow_index(rotor::InflowModel m) {
    return m == rotor::InflowModel::pitt_peters_nonuniform ? 0 : m == rotor::InflowModel::pitt_peters_uniform ? 1 : 2;
}
}  // namespace

HelicopterModel::HelicopterModel(HelicopterConfiguration configuration)
    : mass(configuration.mass.mass),
      ixx(configuration.mass.Ixx),
      iyy(configuration.mass.Iyy),
      izz(configuration.mass.Izz),
      ixz(configuration.mass.Ixz),
      cg_x(configuration.cg.x()),
      cg_y(configuration.cg.y()),
      cg_z(configuration.cg.z()),
      inflow_model(inflow_index(configuration.main_rotor.inflow.model)),
      segments(configuration.main_rotor.segment_count),
      base_(std::move(configuration)) {
    // Components exist from construction (with the data-file parameters), so a model can be
    // evaluated before initialize(); initialize() rebuilds them from the current parameters.
    initialize(0.0);
}

void HelicopterModel::initialize(double) {
    if (!(mass > 0)) throw model::ModelError("parameter mass = " + std::to_string(mass) + " must be > 0");
    if (segments < 1 || segments > 200)
        throw model::ModelError("parameter segments = " + std::to_string(segments) + " must be in 1..200");
    if (azimuth_steps < 36 || azimuth_steps > 100000)
        throw model::ModelError("parameter azimuth_steps = " + std::to_string(azimuth_steps) +
                                " must be in 36..100000 (at least 10 deg per step)");
    if (contact_mode < 0 || contact_mode > 2)
        throw model::ModelError("parameter contact_mode = " + std::to_string(contact_mode) +
                                " must be 0 (none), 1 (ground) or 2 (deck input)");
    if (!(initial_altitude >= math::isa_min_altitude && initial_altitude <= math::isa_max_altitude))
        throw model::ModelError("parameter initial_altitude = " + std::to_string(initial_altitude) +
                                " m is outside the ISA model's range");
    active_ = base_;
    active_.mass = {mass, ixx, iyy, izz, ixz};
    active_.cg = Vec3(cg_x, cg_y, cg_z);
    active_.main_rotor.segment_count = segments;
    active_.main_rotor.inflow.model = inflow_from_index(inflow_model);
    body_ = std::make_unique<RigidBody>(active_.mass);  // validates the mass properties
    main_rotor_ = std::make_unique<rotor::MainRotor>(active_.main_rotor);
    tail_rotor_ = std::make_unique<airframe::TailRotor>(active_.tail_rotor);
    stabiliser_ = std::make_unique<airframe::LiftingSurface>(active_.stabiliser);
    fin_ = std::make_unique<airframe::LiftingSurface>(active_.fin);
    fuselage_ = std::make_unique<airframe::Fuselage>(active_.fuselage);
    gear_ = std::make_unique<LandingGear>(active_.landing_gear);
    gear_->validate();
}

std::size_t HelicopterModel::state_size() const { return RigidBody::state_size + main_rotor_->state_count() + 1; }

std::vector<std::string> HelicopterModel::state_names() const {
    std::vector<std::string> n = {"u", "v", "w", "p", "q", "r", "eta0", "eta1", "eta2", "eta3", "x_E", "y_E", "z_E"};
    for (std::size_t i = 0; i < main_rotor_->state_count(); ++i) n.emplace_back(rotor::MainRotor::state_name(i));
    n.emplace_back("lambda_T");
    return n;
}

void HelicopterModel::initial_state(std::span<double> x) const {
    RigidBody::make_state(Vec3(initial_u, initial_v, initial_w), Vec3(initial_p, initial_q, initial_r),
                          {initial_roll, initial_pitch, initial_heading},
                          Vec3(initial_north, initial_east, -initial_altitude),
                          std::span<double, RigidBody::state_size>(x.first<RigidBody::state_size>()));
    main_rotor_->initial_state(x.subspan(kRotorOffset, main_rotor_->state_count()));
    // The tail-rotor inflow starts on its steady branch for the initial flight state.
    const Eigen::Matrix3d c_be = math::dcm_earth_to_body(math::Quaternion(x[6], x[7], x[8], x[9]));
    AirframeState air;
    air.velocity_air = air_velocity(Vec3(initial_u, initial_v, initial_w), c_be, Vec3(wind_north, wind_east, wind_down));
    air.omega = Vec3(initial_p, initial_q, initial_r);
    air.cg = active_.cg;
    const auto atm = math::isa(initial_altitude);
    air.density = atm.density;
    air.speed_of_sound = atm.speed_of_sound;
    x[tail_inflow_index()] = tail_rotor_->steady_inflow(air, tail_collective);
}

double HelicopterModel::fixed_step() const {
    return kTwoPi / (active_.main_rotor.rotor_speed * static_cast<double>(azimuth_steps));
}

DeckState HelicopterModel::deck_state() const {
    if (contact_mode == static_cast<int>(ContactMode::ground)) return DeckState::ground(ground_altitude);
    DeckState d;
    d.point = Vec3(deck_north, deck_east, deck_down);
    d.velocity = Vec3(deck_velocity_north, deck_velocity_east, deck_velocity_down);
    d.attitude = math::dcm_body_to_earth({deck_roll, deck_pitch, deck_heading});
    d.angular_velocity = d.attitude * Vec3(deck_rate_p, deck_rate_q, deck_rate_r);
    return d;
}

HelicopterModel::Evaluation HelicopterModel::evaluate(std::span<const double> x, std::span<double> xdot) const {
    Evaluation e;
    const std::size_t nr = main_rotor_->state_count();
    // Spec §2.2 step 1-2: atmosphere, attitude, air-relative velocity.
    const math::Quaternion eta(x[RigidBody::kEta0], x[RigidBody::kEta1], x[RigidBody::kEta2], x[RigidBody::kEta3]);
    const Eigen::Matrix3d c_be = math::dcm_earth_to_body(eta);
    const Vec3 velocity(x[RigidBody::kU], x[RigidBody::kV], x[RigidBody::kW]);
    const Vec3 omega(x[RigidBody::kP], x[RigidBody::kQ], x[RigidBody::kR]);
    const auto atm = math::isa(-x[RigidBody::kZ]);
    e.air.velocity_air = air_velocity(velocity, c_be, Vec3(wind_north, wind_east, wind_down));
    e.air.omega = omega;
    e.air.cg = active_.cg;
    e.air.density = atm.density;
    e.air.speed_of_sound = atm.speed_of_sound;
    // Step 3-4: component loads from the current states.
    const auto rotor_x = x.subspan(kRotorOffset, nr);
    e.main_rotor = main_rotor_->loads(rotor_x, {collective, longitudinal_cyclic, lateral_cyclic}, e.air);
    e.tail_rotor = tail_rotor_->evaluate(e.air, tail_collective, x[kRotorOffset + nr]);
    e.stabiliser = stabiliser_->evaluate(e.air).loads;
    e.fin = fin_->evaluate(e.air).loads;
    e.fuselage = fuselage_->evaluate(e.air).loads;
    e.total = e.main_rotor.at_cg;
    e.total += e.tail_rotor.loads;
    e.total += e.stabiliser;
    e.total += e.fin;
    e.total += e.fuselage;
    if (contact_mode != static_cast<int>(ContactMode::none)) {
        AirframePose pose;
        pose.cg_position = Vec3(x[RigidBody::kX], x[RigidBody::kY], x[RigidBody::kZ]);
        pose.body_to_earth = c_be.transpose();
        pose.velocity = velocity;
        pose.omega = omega;
        pose.cg = active_.cg;
        e.contact = gear_->loads(pose, deck_state());
        e.total += e.contact.loads;
    }
    // Step 5: rigid body; step 6: rotor states with the body angular acceleration.
    body_->derivatives(std::span<const double, RigidBody::state_size>(x.first<RigidBody::state_size>()), e.total,
                       std::span<double, RigidBody::state_size>(xdot.first<RigidBody::state_size>()));
    const Vec3 omega_dot(xdot[RigidBody::kP], xdot[RigidBody::kQ], xdot[RigidBody::kR]);
    main_rotor_->state_derivatives(rotor_x, e.main_rotor, omega_dot, xdot.subspan(kRotorOffset, nr));
    xdot[kRotorOffset + nr] = e.tail_rotor.inflow_derivative;
    return e;
}

void HelicopterModel::derivatives(double, std::span<const double> x, std::span<double> xdot) const {
    evaluate(x, xdot);
}

void HelicopterModel::end_of_step(double, double, std::span<double> x) {
    // Spec §9.2: renormalise the quaternion after each accepted step.
    const double n = std::sqrt(x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]);
    for (int i = 6; i < 10; ++i) x[static_cast<std::size_t>(i)] /= n;
    // Keep the first-blade azimuth bounded; the rotor sees only sin/cos of it.
    x[kRotorOffset] = std::fmod(x[kRotorOffset], kTwoPi);
    if (x[kRotorOffset] < 0) x[kRotorOffset] += kTwoPi;
}

void HelicopterModel::update_outputs(double, std::span<const double> x) {
    std::vector<double> xdot(x.size());
    const Evaluation e = evaluate(x, xdot);
    const std::size_t nr = main_rotor_->state_count();
    const math::Quaternion eta(x[6], x[7], x[8], x[9]);
    const Eigen::Matrix3d c_be = math::dcm_earth_to_body(eta);
    const math::EulerAngles euler = math::euler_from_quaternion(eta);
    u = x[0], v = x[1], w = x[2], p = x[3], q = x[4], r = x[5];
    north = x[10], east = x[11], down = x[12], altitude = -down;
    const Vec3 v_earth = c_be.transpose() * Vec3(u, v, w);
    velocity_north = v_earth.x(), velocity_east = v_earth.y(), velocity_down = v_earth.z();
    roll = euler.phi, pitch = euler.theta, heading = euler.psi;
    const Vec3 euler_rates = math::euler_rates_from_body_rates(euler, Vec3(p, q, r));
    roll_rate = euler_rates.x(), pitch_rate = euler_rates.y(), heading_rate = euler_rates.z();
    u_dot = xdot[0], v_dot = xdot[1], w_dot = xdot[2];
    // Specific force: what an accelerometer at the cg reads, all forces but gravity over mass.
    const Vec3 f = e.total.force / mass;
    specific_force_x = f.x(), specific_force_y = f.y(), specific_force_z = f.z();
    const Vec3& va = e.air.velocity_air;
    airspeed = va.norm();
    sideslip = airspeed > 1e-9 ? std::asin(std::clamp(va.y() / airspeed, -1.0, 1.0)) : 0.0;
    angle_of_attack = std::atan2(va.z(), va.x());
    rotor_azimuth = std::fmod(x[kRotorOffset], kTwoPi);
    if (rotor_azimuth < 0) rotor_azimuth += kTwoPi;
    beta0 = x[kRotorOffset + 1], beta1s = x[kRotorOffset + 2], beta1c = x[kRotorOffset + 3];
    lambda0 = e.main_rotor.lambda0, lambda1s = e.main_rotor.lambda1s, lambda1c = e.main_rotor.lambda1c;
    lambda_tail = x[kRotorOffset + nr];
    disc_tilt_forward = e.main_rotor.tpp_tilt_forward;
    disc_tilt_starboard = e.main_rotor.tpp_tilt_starboard;
    main_rotor_thrust = e.main_rotor.thrust;
    main_rotor_torque = e.main_rotor.torque;
    main_rotor_power = e.main_rotor.power;
    thrust_coefficient = e.main_rotor.ct;
    tail_rotor_thrust = e.tail_rotor.thrust;
    contact_force = e.contact.total_normal_force;
    contact_points = e.contact.points_in_contact;
    gear_height = e.contact.min_height;
    gear_closing_speed = e.contact.closing_speed;
    tail_rotor_vortex_ring = e.tail_rotor.vortex_ring;
    pitt_peters_outside_range = e.main_rotor.wake_skew_clipped;
}

}  // namespace rotorsim::vehicle
