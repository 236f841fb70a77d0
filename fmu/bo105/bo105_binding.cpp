// Bo105.fmu: the blade-element MBB Bo105 (src/vehicle/data/bo105.toml).
#include "export/fmu_definition.hpp"
#include "export/fmu_documentation.hpp"
#include "helicopter_variables.hpp"

namespace rotorsim::fmu {

const FmuDefinition& fmu_definition() {
    static const FmuDefinition definition{
        "Bo105", "{8b6e1f27-3c94-4d0a-b5e8-2f7a9c1d6e40}",
        [](const std::string&) { return std::make_unique<analysis::TrimmedHelicopterModel>(vehicle::builtin_configuration("bo105")); },
        [](model::Model& m, VariableTable& t) { bind_helicopter_variables(static_cast<analysis::TrimmedHelicopterModel&>(m), t); }};
    return definition;
}

const FmuDocumentation& fmu_documentation() {
    static const FmuDocumentation doc{"Bo105",
        "MBB Bo105: blade-element hingeless main rotor as a centre spring (second-order multiblade flapping, Pitt-Peters inflow), "
        "actuator-disc tail rotor, stabiliser, fin, fuselage, rigid body, landing gear (rotorsim)",
        10.0, 0.01};
    return doc;
}

}  // namespace rotorsim::fmu
