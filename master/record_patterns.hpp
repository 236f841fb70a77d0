#pragma once
// --record and --record-only: which variables become result columns.
//
// A pattern is a variable's exact column name ("Comp.var" in a system, "var" for one FMU; also a
// system output "<system>.<connector>"), or else a glob on those names as fnmatch(3) without
// flags: '*' and '?' match any characters, '.' included ("heli.*", "*.position*"), "[...]" is a
// set ("[!...]" its complement) and '\' quotes the next character. An exact name is tried first,
// so a Modelica name such as "a.x[1]" needs no quoting. A pattern that matches nothing is an
// error.
//
// Columns, in this order:
//  1. the scenario's own columns (every output of every component, then the system's outputs),
//     all of them, or with any --record-only only those a pattern (of either option) matches;
//  2. every other variable a pattern matches, component by component in declaration order, each
//     in modelDescription order (locals, parameters, inputs...). The order of the options on the
//     command line does not matter.
#include <string>
#include <vector>

#include "master/scenario.hpp"

namespace rotorsim::master {

// Rebuilds s.columns as above. `record` adds to the default columns; any `record_only` pattern
// drops the default columns that no pattern matches. Throws InputError for a pattern that matches
// nothing (naming the closest reason for an exact name).
void select_columns(Scenario& s, const std::vector<std::string>& record, const std::vector<std::string>& record_only);

}  // namespace rotorsim::master
