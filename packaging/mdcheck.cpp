// Build-time check that an FMU binding and its modelDescription.xml say the same thing:
// identity (modelIdentifier, GUID), log categories, and for every variable the value reference,
// type, causality, variability, initial and start value. Also insists on what FMI tools show
// users: a description for every variable and a unit for every Real. Exits 1 listing every
// difference, so a drift fails the build instead of surfacing in someone's importer.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "export/fmu_definition.hpp"
#include "master/model_description.hpp"

using namespace rotorsim;

namespace {

std::string binding_start(const fmu::Variable& v) {
    char buf[64];
    switch (v.type) {
        case fmu::VarType::Real: std::snprintf(buf, sizeof buf, "%.17g", v.real()); return buf;
        case fmu::VarType::Integer: return std::to_string(v.integer());
        case fmu::VarType::Boolean: return v.boolean() ? "true" : "false";
        case fmu::VarType::String: return v.string();
    }
    return {};
}

bool same_start(const fmu::Variable& v, const std::string& xml) {
    switch (v.type) {
        case fmu::VarType::Real: {
            char* end = nullptr;
            const double d = std::strtod(xml.c_str(), &end);
            return end && *end == '\0' && d == v.real();
        }
        case fmu::VarType::Integer: return xml == std::to_string(v.integer());
        case fmu::VarType::Boolean: return (xml == "true" || xml == "1") == v.boolean() &&
                                           (xml == "true" || xml == "1" || xml == "false" || xml == "0");
        case fmu::VarType::String: return xml == v.string();
    }
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: " << argv[0] << " modelDescription.xml\n";
        return 2;
    }
    const std::string path = argv[1];
    std::vector<std::string> problems;
    auto problem = [&](const std::string& p) { problems.push_back(p); };
    try {
        const master::ModelDescription md = master::parse_model_description(path);
        const fmu::FmuDefinition& def = fmu::fmu_definition();
        if (!md.co_simulation) problem("no <CoSimulation> element");
        else if (md.co_simulation->model_identifier != def.model_identifier)
            problem("modelIdentifier " + md.co_simulation->model_identifier + " != binding " + def.model_identifier);
        if (md.guid != def.guid) problem("guid " + md.guid + " != binding " + def.guid);
        if (md.log_categories != fmu::log_categories())
            problem("<LogCategories> must list exactly the export layer's categories, in its order");

        auto model = def.make_model("");
        fmu::VariableTable table;
        def.bind_variables(*model, table);
        for (const auto& v : table.all()) {
            const master::ScalarVariable* x = md.find(v.name);
            if (!x) {
                problem("variable " + v.name + " is in the binding but not in the XML");
                continue;
            }
            const std::string where = "variable " + v.name + ": ";
            if (x->value_reference != v.vr)
                problem(where + "valueReference " + std::to_string(x->value_reference) + " != binding " +
                        std::to_string(v.vr));
            if (x->type != fmu::to_string(v.type)) problem(where + "type " + x->type + " != binding " + fmu::to_string(v.type));
            if (x->causality != fmu::to_string(v.causality))
                problem(where + "causality " + x->causality + " != binding " + fmu::to_string(v.causality));
            if (x->variability != fmu::to_string(v.variability))
                problem(where + "variability " + x->variability + " != binding " + fmu::to_string(v.variability));
            if (x->initial != fmu::to_string(v.initial))
                problem(where + "initial '" + x->initial + "' != binding '" + fmu::to_string(v.initial) + "'");
            if (v.has_start()) {
                if (!x->start) problem(where + "the XML has no start value; the binding starts at " + binding_start(v));
                else if (!same_start(v, *x->start))
                    problem(where + "start " + *x->start + " != binding " + binding_start(v));
            } else if (x->start) {
                problem(where + "the XML gives a start value for a calculated variable");
            }
            if (x->description.empty()) problem(where + "no description");
            if (v.type == fmu::VarType::Real && x->unit.empty() && x->declared_type.empty())
                problem(where + "a Real without a unit");
        }
        for (const auto& x : md.variables) {
            bool found = false;
            for (const auto& v : table.all()) found = found || v.name == x.name;
            if (!found) problem("variable " + x.name + " is in the XML but not in the binding");
        }
    } catch (const std::exception& e) {
        problem(e.what());
    }
    if (problems.empty()) return 0;
    for (const auto& p : problems) std::cerr << path << ": " << p << "\n";
    std::cerr << path << ": " << problems.size() << " difference(s) between the XML and the binding\n";
    return 1;
}
