#pragma once
// The parts of an FMI 2.0 modelDescription.xml the master (and the build's binding check) need,
// parsed with libxml2 with no network access and no entity expansion, and checked against the
// standard's rules (../shared/notes/fmi2-cs-facts.md section 9).
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim::master {

// A problem with an input file: the message names the file and the element.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ScalarVariable {
    std::string name;
    std::uint32_t value_reference = 0;
    int line = 0;  // source line of the <ScalarVariable>, for messages
    std::string description;
    std::string type;         // "Real", "Integer", "Boolean", "String", "Enumeration"
    std::string causality;    // effective value (default "local")
    std::string variability;  // effective value (default "continuous")
    std::string initial;      // effective value ("" where none is allowed)
    std::optional<std::string> start;  // the start attribute as written
    std::string unit;          // Real only; "" when absent
    std::string display_unit;  // Real only
    std::string declared_type;
    std::optional<std::size_t> derivative;  // 1-based index of the state this is the derivative of
};

struct CoSimulationCapabilities {
    std::string model_identifier;
    bool can_handle_variable_step = false;
    bool can_get_and_set_state = false;
    bool can_serialize_state = false;
    bool needs_execution_tool = false;
    bool can_be_instantiated_only_once = false;
};

struct DefaultExperiment {
    std::optional<double> start_time, stop_time, tolerance, step_size;
};

struct OutputDependency {
    std::size_t index = 0;  // 1-based index into variables
    std::optional<std::vector<std::size_t>> dependencies;  // absent = depends on everything
};

struct ModelDescription {
    std::string fmi_version;
    std::string model_name;
    std::string guid;
    std::optional<CoSimulationCapabilities> co_simulation;
    bool has_model_exchange = false;
    std::vector<std::string> log_categories;
    DefaultExperiment default_experiment;
    std::vector<ScalarVariable> variables;     // in document order (index = position + 1)
    std::vector<OutputDependency> outputs;     // ModelStructure/Outputs
    std::vector<std::size_t> initial_unknowns; // ModelStructure/InitialUnknowns indices
    std::vector<std::size_t> derivatives;      // ModelStructure/Derivatives indices

    const ScalarVariable* find(const std::string& name) const;
    // 1-based index of `v` (which must point into `variables`).
    std::size_t index_of(const ScalarVariable* v) const { return static_cast<std::size_t>(v - variables.data()) + 1; }
};

// Parse and check `xml_path`. Throws InputError naming the file and the offending element.
// With `xsd_path` non-empty, the document is first validated against that schema.
// `display_name` names the file in messages (default: `xml_path`); the master passes
// "<name>.fmu: modelDescription.xml" so messages do not show the temporary extraction folder.
ModelDescription parse_model_description(const std::string& xml_path, const std::string& xsd_path = {},
                                         const std::string& display_name = {});

}  // namespace rotorsim::master
