#include "export/variable_table.hpp"

#include <stdexcept>

namespace rotorsim::fmu {

const char* to_string(VarType t) {
    switch (t) {
        case VarType::Real: return "Real";
        case VarType::Integer: return "Integer";
        case VarType::Boolean: return "Boolean";
        case VarType::String: return "String";
    }
    return "?";
}
const char* to_string(Causality c) {
    switch (c) {
        case Causality::parameter: return "parameter";
        case Causality::calculatedParameter: return "calculatedParameter";
        case Causality::input: return "input";
        case Causality::output: return "output";
        case Causality::local: return "local";
        case Causality::independent: return "independent";
    }
    return "?";
}
const char* to_string(Variability v) {
    switch (v) {
        case Variability::constant: return "constant";
        case Variability::fixed: return "fixed";
        case Variability::tunable: return "tunable";
        case Variability::discrete: return "discrete";
        case Variability::continuous: return "continuous";
    }
    return "?";
}
const char* to_string(Initial i) {
    switch (i) {
        case Initial::none: return "";
        case Initial::exact: return "exact";
        case Initial::approx: return "approx";
        case Initial::calculated: return "calculated";
    }
    return "?";
}

Initial default_initial(Causality c, Variability v) {
    // FMI 2.0 table of causality x variability (facts note section 9): (A) exact, (B) calculated,
    // (C) calculated, (D)/(E) none.
    switch (c) {
        case Causality::parameter: return Initial::exact;
        case Causality::calculatedParameter: return Initial::calculated;
        case Causality::input:
        case Causality::independent: return Initial::none;
        case Causality::output:
        case Causality::local:
            return v == Variability::constant ? Initial::exact : Initial::calculated;
    }
    return Initial::none;
}

namespace {
Variable make(std::string name, fmi2ValueReference vr, VarType type, Causality c, Variability v,
              std::optional<Initial> initial, void* value) {
    Variable x;
    x.name = std::move(name);
    x.vr = vr;
    x.type = type;
    x.causality = c;
    x.variability = v;
    x.initial = initial.value_or(default_initial(c, v));
    x.value = value;
    return x;
}
}  // namespace

Variable& VariableTable::real(fmi2ValueReference vr, std::string name, double& value, Causality c,
                              Variability v, std::optional<Initial> initial) {
    return add(make(std::move(name), vr, VarType::Real, c, v, initial, &value));
}
Variable& VariableTable::integer(fmi2ValueReference vr, std::string name, int& value, Causality c,
                                 Variability v, std::optional<Initial> initial) {
    return add(make(std::move(name), vr, VarType::Integer, c, v, initial, &value));
}
Variable& VariableTable::boolean(fmi2ValueReference vr, std::string name, bool& value, Causality c,
                                 Variability v, std::optional<Initial> initial) {
    return add(make(std::move(name), vr, VarType::Boolean, c, v, initial, &value));
}
Variable& VariableTable::string(fmi2ValueReference vr, std::string name, std::string& value, Causality c,
                                Variability v, std::optional<Initial> initial) {
    return add(make(std::move(name), vr, VarType::String, c, v, initial, &value));
}

Variable& VariableTable::add(Variable v) {
    if (v.type != VarType::Real && v.variability == Variability::continuous)
        throw std::logic_error("variable " + v.name + ": only Real variables may be continuous");
    auto key = std::make_pair(static_cast<int>(v.type), v.vr);
    if (index_.count(key))
        throw std::logic_error("variable " + v.name + ": value reference " + std::to_string(v.vr) +
                               " is used twice for " + to_string(v.type));
    index_[key] = vars_.size();
    vars_.push_back(std::move(v));
    return vars_.back();
}

const Variable* VariableTable::find(VarType type, fmi2ValueReference vr) const {
    auto it = index_.find({static_cast<int>(type), vr});
    return it == index_.end() ? nullptr : &vars_[it->second];
}

}  // namespace rotorsim::fmu
