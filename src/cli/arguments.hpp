#pragma once
// Command-line argument helpers shared by the rotorsim subcommands.
#include <string>
#include <vector>

#include "vehicle/helicopter_model.hpp"

namespace rotorsim::cli {

// "a" or "a:b:c" (inclusive of b within half a step); `what` names the option in errors.
std::vector<double> parse_range(const std::string& s, const std::string& what);

// "name=value" of a vehicle parameter (mass, ixx, ..., cg_x, inflow_model, ...).
void set_parameter(vehicle::HelicopterModel& m, const std::string& assignment);

// "name=value" split and the value parsed as a number; `what` names the option in errors.
std::pair<std::string, double> parse_assignment(const std::string& assignment, const std::string& what);

}  // namespace rotorsim::cli
