#pragma once
// Reading an SSP 1.0 system structure (.ssd, with .ssv parameter sets) into plain data. XML only:
// matching the connectors against the FMUs' modelDescriptions happens in scenario.cpp, once
// the FMUs are loaded. Elements are matched by namespace URI + local name, never by prefix.
#include <optional>
#include <string>
#include <vector>

namespace rotorsim::master {

inline constexpr const char* kSsdNs = "http://ssp-standard.org/SSP1/SystemStructureDescription";
inline constexpr const char* kSscNs = "http://ssp-standard.org/SSP1/SystemStructureCommon";
inline constexpr const char* kSsvNs = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";

struct SspConnector {
    std::string name, kind;
    std::string type;  // "" when the connector has no type element (taken from the FMU)
    std::string unit;  // ssc:Real unit, "" when absent
    int line = 0;
};

// One parameter value from an .ssv (or an inline set), names already carrying the binding prefix.
struct SspParameter {
    std::string name, type, value, unit;
    std::string where;  // "<ssv file>: Parameter \"x\" (line N)"
};

struct SspComponent {
    std::string name, source;  // source as written
    std::string path;          // resolved file-system path of the .fmu
    std::vector<SspConnector> connectors;
    std::vector<SspParameter> parameters;  // in binding/document order: later wins
    int line = 0;
};

struct SspConnection {
    std::string start_element, start_connector, end_element, end_connector;  // element "" = the system
    bool linear = false;
    double factor = 1, offset = 0;
    int line = 0;
};

struct SspSystem {
    std::string file;  // display name for messages
    std::string name, system_name;
    std::vector<SspConnector> connectors;   // the system's own connectors
    std::vector<SspParameter> parameters;   // system-level bindings (names "component.var" or connector)
    std::vector<SspComponent> components;
    std::vector<SspConnection> connections;
    std::optional<double> start, stop, step;  // step from the org.example.rotorsim annotation
    std::vector<std::string> parameter_files;  // resolved paths of the .ssv files it read
};

// Validates `path` against SystemStructureDescription.xsd and reads it. `confine_dir`, if not
// empty, is a folder every referenced file must stay inside (the extracted .ssp). Throws
// InputError "<display>: <element> (line N): <what>".
SspSystem read_ssd(const std::string& path, const std::string& display, const std::string& confine_dir = {});

}  // namespace rotorsim::master
