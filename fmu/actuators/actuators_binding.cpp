// Actuators.fmu: four ActuatorChannel servos. Value references per channel i = 1..4 at 100 i + k
// (k = 1..13 parameters, 50 the command, 60/61 position and rate), names "ch<i>_<name>".
#include <string>

#include "export/fmu_definition.hpp"
#include "sensors/actuators_model.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "Actuators",
        "{3c0b7e52-8a41-4f0e-b6d2-5e9a71c4d1a8}",
        [](const std::string&) { return std::make_unique<sensors::ActuatorsModel>(); },
        [](model::Model& base, VariableTable& t) {
            auto& m = static_cast<sensors::ActuatorsModel&>(base);
            using C = Causality;
            using V = Variability;
            for (int i = 0; i < sensors::ActuatorsModel::kChannels; ++i) {
                const std::string n = "ch" + std::to_string(i + 1) + "_";
                const fmi2ValueReference b = 100u * static_cast<fmi2ValueReference>(i + 1);
                auto& p = m.parameters[i];
                t.integer(b + 1, n + "order", p.order, C::parameter, V::fixed);
                t.real(b + 2, n + "bandwidth", p.bandwidth, C::parameter, V::fixed);
                t.real(b + 3, n + "natural_frequency", p.natural_frequency, C::parameter, V::fixed);
                t.real(b + 4, n + "damping_ratio", p.damping_ratio, C::parameter, V::fixed);
                t.boolean(b + 5, n + "position_limits_on", p.position_limits_on, C::parameter, V::fixed);
                t.real(b + 6, n + "position_min", p.position_min, C::parameter, V::fixed);
                t.real(b + 7, n + "position_max", p.position_max, C::parameter, V::fixed);
                t.boolean(b + 8, n + "rate_limit_on", p.rate_limit_on, C::parameter, V::fixed);
                t.real(b + 9, n + "rate_limit", p.rate_limit, C::parameter, V::fixed);
                t.real(b + 10, n + "deadband", p.deadband, C::parameter, V::fixed);
                t.real(b + 11, n + "hysteresis", p.hysteresis, C::parameter, V::fixed);
                t.real(b + 12, n + "delay", p.delay, C::parameter, V::fixed);
                t.real(b + 13, n + "initial_position", p.initial_position, C::parameter, V::fixed);
                t.real(b + 50, n + "command", m.command[i], C::input);
                t.real(b + 60, n + "position", m.position[i], C::output);
                t.real(b + 61, n + "rate", m.rate[i], C::output);
            }
        }};
    return definition;
}

}  // namespace rotorsim::fmu
