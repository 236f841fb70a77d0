// ShipMotion.fmu: the ShipMotionModel (src/ship/ship_motion_model.hpp) — a Type 22 frigate at
// constant speed and heading with 6-DOF motion in a seeded irregular sea, landing-spot kinematics
// in earth NED axes. Value references: parameters 1-26, calculated parameters 40-50, outputs
// 100-125. Variable names are the model's member names (so a rejected parameter's error message
// names the FMU variable). Frames, signs and sources: documentation/index.html.
#include <memory>
#include <string>

#include "export/fmu_definition.hpp"
#include "ship/ship_motion_model.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "ShipMotion",
        "{4b7751d3-8cdb-422c-b3c8-087a53a89810}",
        [](const std::string&) { return std::make_unique<ship::ShipMotionModel>(); },
        [](model::Model& base, VariableTable& t) {
            auto& m = static_cast<ship::ShipMotionModel&>(base);
            using C = Causality;
            using V = Variability;
            t.real(1, "ship_speed", m.ship_speed, C::parameter, V::fixed);
            t.real(2, "ship_heading", m.ship_heading, C::parameter, V::fixed);
            t.real(3, "initial_north", m.initial_north, C::parameter, V::fixed);
            t.real(4, "initial_east", m.initial_east, C::parameter, V::fixed);
            t.integer(5, "sea_state", m.sea_state, C::parameter, V::fixed);
            t.real(6, "significant_wave_height", m.significant_wave_height, C::parameter, V::fixed);
            t.real(7, "peak_period", m.peak_period, C::parameter, V::fixed);
            t.integer(8, "spectrum", m.spectrum, C::parameter, V::fixed);
            t.real(9, "jonswap_gamma", m.jonswap_gamma, C::parameter, V::fixed);
            t.real(10, "wave_direction_from", m.wave_direction_from, C::parameter, V::fixed);
            t.integer(11, "seed", m.seed, C::parameter, V::fixed);
            t.integer(12, "frequency_count", m.frequency_count, C::parameter, V::fixed);
            t.integer(13, "direction_count", m.direction_count, C::parameter, V::fixed);
            t.boolean(14, "long_crested", m.long_crested, C::parameter, V::fixed);
            t.real(15, "spot_x", m.spot_x, C::parameter, V::fixed);
            t.real(16, "spot_y", m.spot_y, C::parameter, V::fixed);
            t.real(17, "spot_height_above_waterline", m.spot_height_above_waterline, C::parameter, V::fixed);
            t.real(18, "hull_length", m.hull_length, C::parameter, V::fixed);
            t.real(19, "hull_beam", m.hull_beam, C::parameter, V::fixed);
            t.real(20, "hull_draught", m.hull_draught, C::parameter, V::fixed);
            t.real(21, "hull_block_coefficient", m.hull_block_coefficient, C::parameter, V::fixed);
            t.real(22, "roll_period", m.roll_period, C::parameter, V::fixed);
            t.real(23, "roll_damping_ratio", m.roll_damping_ratio, C::parameter, V::fixed);
            t.real(24, "roll_effective_slope", m.roll_effective_slope, C::parameter, V::fixed);
            t.real(25, "yaw_factor", m.yaw_factor, C::parameter, V::fixed);
            t.real(26, "cg_height_above_waterline", m.cg_height_above_waterline, C::parameter, V::fixed);
            t.real(40, "used_significant_wave_height", m.used_significant_wave_height, C::calculatedParameter, V::fixed);
            t.real(41, "used_peak_period", m.used_peak_period, C::calculatedParameter, V::fixed);
            t.real(42, "relative_wave_direction", m.relative_wave_direction, C::calculatedParameter, V::fixed);
            t.real(43, "spot_z", m.spot_z, C::calculatedParameter, V::fixed);
            t.integer(44, "component_count", m.component_count, C::calculatedParameter, V::fixed);
            t.real(45, "component_significant_wave_height", m.component_significant_wave_height, C::calculatedParameter, V::fixed);
            t.real(46, "expected_heave_rms", m.expected_heave_rms, C::calculatedParameter, V::fixed);
            t.real(47, "expected_roll_rms", m.expected_roll_rms, C::calculatedParameter, V::fixed);
            t.real(48, "expected_pitch_rms", m.expected_pitch_rms, C::calculatedParameter, V::fixed);
            t.real(49, "expected_deck_vertical_displacement_rms", m.expected_deck_vertical_displacement_rms, C::calculatedParameter, V::fixed);
            t.real(50, "expected_deck_vertical_velocity_rms", m.expected_deck_vertical_velocity_rms, C::calculatedParameter, V::fixed);
            t.real(100, "spot_position_north", m.spot_position_north, C::output, V::continuous);
            t.real(101, "spot_position_east", m.spot_position_east, C::output, V::continuous);
            t.real(102, "spot_position_down", m.spot_position_down, C::output, V::continuous);
            t.real(103, "spot_velocity_north", m.spot_velocity_north, C::output, V::continuous);
            t.real(104, "spot_velocity_east", m.spot_velocity_east, C::output, V::continuous);
            t.real(105, "spot_velocity_down", m.spot_velocity_down, C::output, V::continuous);
            t.real(106, "spot_acceleration_north", m.spot_acceleration_north, C::output, V::continuous);
            t.real(107, "spot_acceleration_east", m.spot_acceleration_east, C::output, V::continuous);
            t.real(108, "spot_acceleration_down", m.spot_acceleration_down, C::output, V::continuous);
            t.real(109, "deck_roll", m.deck_roll, C::output, V::continuous);
            t.real(110, "deck_pitch", m.deck_pitch, C::output, V::continuous);
            t.real(111, "deck_heading", m.deck_heading, C::output, V::continuous);
            t.real(112, "deck_roll_rate", m.deck_roll_rate, C::output, V::continuous);
            t.real(113, "deck_pitch_rate", m.deck_pitch_rate, C::output, V::continuous);
            t.real(114, "deck_heading_rate", m.deck_heading_rate, C::output, V::continuous);
            t.real(115, "deck_body_rate_p", m.deck_body_rate_p, C::output, V::continuous);
            t.real(116, "deck_body_rate_q", m.deck_body_rate_q, C::output, V::continuous);
            t.real(117, "deck_body_rate_r", m.deck_body_rate_r, C::output, V::continuous);
            t.real(118, "deck_body_acceleration_p", m.deck_body_acceleration_p, C::output, V::continuous);
            t.real(119, "deck_body_acceleration_q", m.deck_body_acceleration_q, C::output, V::continuous);
            t.real(120, "deck_body_acceleration_r", m.deck_body_acceleration_r, C::output, V::continuous);
            t.real(121, "cg_position_north", m.cg_position_north, C::output, V::continuous);
            t.real(122, "cg_position_east", m.cg_position_east, C::output, V::continuous);
            t.real(123, "cg_position_down", m.cg_position_down, C::output, V::continuous);
            t.real(124, "ship_heave", m.ship_heave, C::output, V::continuous);
            t.real(125, "wave_elevation_at_cg", m.wave_elevation_at_cg, C::output, V::continuous);
        }};
    return definition;
}

}  // namespace rotorsim::fmu
