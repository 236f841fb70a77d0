#pragma once
// The variables of a helicopter FMU (Puma.fmu, Bo105.fmu): one table serves both, so the two
// FMUs have the same interface and differ only in their vehicle data.
// Value references: parameters 1-99, inputs 100-199, outputs 200-299.
#include "export/variable_table.hpp"
#include "analysis/trimmed_helicopter.hpp"

namespace rotorsim::fmu {

void bind_helicopter_variables(analysis::TrimmedHelicopterModel& m, VariableTable& t);

}  // namespace rotorsim::fmu
