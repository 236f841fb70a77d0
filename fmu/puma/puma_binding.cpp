// Puma.fmu: the blade-element SA330 Puma (src/vehicle/data/puma.toml).
#include "export/fmu_definition.hpp"
#include "export/fmu_documentation.hpp"
#include "helicopter_variables.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "Puma", "{5d2a8c41-7e3b-4f96-a0d5-9b1c6e2f4a73}",
        [](const std::string&) { return std::make_unique<analysis::TrimmedHelicopterModel>(vehicle::builtin_configuration("puma")); },
        [](model::Model& m, VariableTable& t) { bind_helicopter_variables(static_cast<analysis::TrimmedHelicopterModel&>(m), t); }};
    return definition;
}

const FmuDocumentation& fmu_documentation() {
    static const FmuDocumentation doc{"Puma",
        "Aerospatiale SA330 Puma: blade-element main rotor (second-order multiblade flapping, Pitt-Peters inflow), "
        "actuator-disc tail rotor, stabiliser, fin, fuselage, rigid body, landing gear (rotorsim)",
        10.0, 0.01};
    return doc;
}

}  // namespace rotorsim::fmu
