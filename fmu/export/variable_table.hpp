#pragma once
// The variables of one FMU instance, declared once by its binding: value reference, name, type,
// causality, variability, and where the value lives (a member of the model). The export layer
// serves fmi2Get/Set from this table, and the build checks it against modelDescription/<Name>.xml
// (tools/mdcheck) so the two cannot drift.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fmi2/fmi2TypesPlatform.h"

namespace rotorsim::fmu {

enum class VarType { Real, Integer, Boolean, String };
enum class Causality { parameter, calculatedParameter, input, output, local, independent };
enum class Variability { constant, fixed, tunable, discrete, continuous };
enum class Initial { none, exact, approx, calculated };

const char* to_string(VarType);
const char* to_string(Causality);
const char* to_string(Variability);
const char* to_string(Initial);

// The FMI 2.0 default for `initial` given causality and variability (facts note section 9).
Initial default_initial(Causality, Variability);

struct Variable {
    std::string name;
    fmi2ValueReference vr = 0;
    VarType type = VarType::Real;
    Causality causality = Causality::local;
    Variability variability = Variability::continuous;
    Initial initial = Initial::none;
    void* value = nullptr;  // double*, int*, bool*, std::string* by type
    // What FMI tools show users (used to write modelDescription.xml, packaging/mdgen.cpp).
    std::string description;
    std::string unit;          // a unit name of packaging/units (Real only)
    std::string display_unit;  // e.g. deg for rad, kt for m/s
    // An output computed from the states and time only (no direct feedthrough from an input):
    // declared with dependencies="" so masters need not iterate (facts note section 9).
    bool from_states_only = false;

    // Chained after a declaration: table.real(...).describe("Airspeed", "m/s", "kt").
    Variable& describe(std::string text, std::string unit_name = {}, std::string display = {}) {
        description = std::move(text);
        unit = std::move(unit_name);
        display_unit = std::move(display);
        return *this;
    }
    Variable& states_only() {
        from_states_only = true;
        return *this;
    }

    double& real() const { return *static_cast<double*>(value); }
    int& integer() const { return *static_cast<int*>(value); }
    bool& boolean() const { return *static_cast<bool*>(value); }
    std::string& string() const { return *static_cast<std::string*>(value); }
    bool has_start() const { return initial == Initial::exact || initial == Initial::approx ||
                                    causality == Causality::input; }
};

class VariableTable {
public:
    // Declare a variable. `initial` defaults to the standard's default for the combination.
    Variable& real(fmi2ValueReference vr, std::string name, double& value, Causality c,
                   Variability v = Variability::continuous, std::optional<Initial> initial = {});
    Variable& integer(fmi2ValueReference vr, std::string name, int& value, Causality c,
                      Variability v = Variability::discrete, std::optional<Initial> initial = {});
    Variable& boolean(fmi2ValueReference vr, std::string name, bool& value, Causality c,
                      Variability v = Variability::discrete, std::optional<Initial> initial = {});
    Variable& string(fmi2ValueReference vr, std::string name, std::string& value, Causality c,
                     Variability v = Variability::fixed, std::optional<Initial> initial = {});

    // nullptr when the value reference is unknown for that type.
    const Variable* find(VarType type, fmi2ValueReference vr) const;
    const std::vector<Variable>& all() const { return vars_; }

private:
    Variable& add(Variable v);
    std::vector<Variable> vars_;
    std::map<std::pair<int, fmi2ValueReference>, std::size_t> index_;
};

}  // namespace rotorsim::fmu
