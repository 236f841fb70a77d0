#pragma once
// What a run simulates, whichever file it came from: the loaded FMUs (one per component), the
// checked connections between their variables, the values to apply before initialization,
// and the columns to record. Building it performs every check that needs the
// modelDescriptions (connector kind = causality, types, units, at most one source per input),
// so a scenario that exists is one that can be run.
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "master/fmu_loader.hpp"
#include "master/temp_dir.hpp"

namespace rotorsim::master {

struct VarId {
    std::size_t comp = 0;
    std::size_t var = 0;  // 0-based position in that component's md().variables
    bool operator==(const VarId&) const = default;
};

struct Link {
    VarId src, dst;
    double factor = 1, offset = 0;  // ssc:LinearTransformation (Real only)
    bool init_only = false;          // calculatedParameter -> parameter: carried once, at initialization
    std::string where;               // "<file>: Connection (line N)"
};

using Value = std::variant<double, int, bool, std::string>;  // Real, Integer/Enumeration, Boolean, String

struct Assignment {
    VarId target;
    Value value;
    std::string where;  // "--set x=1" or "<ssv>: Parameter \"x\" (line N)"
};

struct Column {
    std::string name;
    VarId var;
};

struct Scenario {
    std::string file;            // display name of the .fmu/.ssd/.ssp
    bool is_system = false;      // column and --set names carry the component prefix
    std::string system_name;
    std::vector<std::string> names;  // component (instance) names
    std::vector<std::unique_ptr<Fmu>> fmus;
    std::vector<Link> links;
    std::vector<Assignment> assignments;  // applied in order: later wins
    std::vector<Column> columns;
    std::optional<double> start, stop, step, tolerance;
    // "<system>.<connector>" of system input/parameter connectors -> the element variables they feed.
    std::vector<std::pair<std::string, VarId>> system_inputs;
    // Files on disk this run reads (the .fmu/.ssd/.ssp, an .ssd's FMUs and .ssv files), so that
    // --output can never overwrite one of them.
    std::vector<std::string> input_files;

    const ScalarVariable& var(const VarId& v) const { return fmus[v.comp]->md().variables[v.var]; }
    std::string qualified(const VarId& v) const;  // "Comp.var" (system) or "var"
};

// A single FMU run: one component named after the modelIdentifier, every output recorded.
Scenario load_fmu_scenario(const std::string& fmu_path, TempDir& tmp);
// An SSP system: `path` is an .ssd file or an .ssp archive (extracted into `tmp`).
Scenario load_ssp_scenario(const std::string& path, TempDir& tmp);

// The variable "Comp.var" (system) or "var" (single FMU) names; throws InputError "<where>: <why not>"
// (`where` usually "<file>: <option or line>"). (--record patterns: record_patterns.hpp.)
VarId resolve_variable(const Scenario& s, const std::string& name, const std::string& where);
// "--set Comp.var=value" (system) or "--set var=value" (single FMU). Throws InputError.
void add_set_option(Scenario& s, const std::string& spec);
// Warns, on stderr, of every input that nothing feeds: no connection, no system connector, no
// .ssv value and no --set (it keeps its start value: a classic silent error). Call it once the
// --set options are applied. `fed_by_test_inputs`: the variables --events/--input give values.
void warn_unconnected_inputs(const Scenario& s, const std::vector<VarId>& fed_by_test_inputs = {});

// Parses `text` as a value of the variable's type (XSD lexical forms). nullopt if it is not one.
std::optional<Value> parse_value(const ScalarVariable& v, const std::string& text);
// Why a value parsed for `v` may not be applied ("" = it may): a NaN or infinite Real, which the
// XSD lexical form allows but which would only turn every result into NaN.
std::string why_not_applicable(const Value& value);
// Whether the master may set `v` before initialization / in initialization mode (FMI 2.0
// section 4.2.4), and if not, why ("" = settable).
std::string why_not_settable(const ScalarVariable& v);

}  // namespace rotorsim::master
