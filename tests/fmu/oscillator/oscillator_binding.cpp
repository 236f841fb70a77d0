#include "export/fmu_definition.hpp"
#include "oscillator_model.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "Oscillator",
        "{6f1d2f2e-3b8a-4d43-9a57-0c7e2a1f5b10}",
        [](const std::string&) { return std::make_unique<test::OscillatorModel>(); },
        [](model::Model& base, VariableTable& t) {
            auto& m = static_cast<test::OscillatorModel&>(base);
            using C = Causality;
            using V = Variability;
            t.real(1, "mass", m.mass, C::parameter, V::fixed);
            t.real(2, "stiffness", m.stiffness, C::parameter, V::fixed);
            t.real(3, "damping", m.damping, C::parameter, V::tunable);
            t.real(4, "x0", m.x0, C::parameter, V::fixed);
            t.real(5, "v0", m.v0, C::parameter, V::fixed);
            t.boolean(6, "use_rk4", m.use_rk4, C::parameter, V::fixed);
            t.real(7, "rk4_step", m.rk4_step, C::parameter, V::fixed);
            t.string(8, "label", m.label, C::parameter, V::fixed);
            t.real(10, "force", m.force, C::input);
            t.real(20, "position", m.position, C::output);
            t.real(21, "velocity", m.velocity, C::output);
            t.real(22, "acceleration", m.acceleration, C::output);
            t.real(23, "energy", m.energy, C::output);
            t.integer(24, "steps_taken", m.steps_taken, C::output);
            t.boolean(25, "moving_up", m.moving_up, C::output);
        }};
    return definition;
}

}  // namespace rotorsim::fmu
