#pragma once
// Declared metrics of one run, computed from its result (the CSV the run wrote, streamed row by
// row, so a 190 s ship landing's 40 MB never sits in memory). A metric is declared as
// "NAME=FUNCTION(ARGUMENTS)", e.g.
//   td_error=when(hypot(heli.north - ship.spot_position_north, heli.east - ship.spot_position_east), heli.contact_force > 0)
// Functions (E an expression over result columns, C a condition, see expression.hpp):
//   initial(E) final(E) min(E) max(E)   value on the first / last row, extremes over all rows
//   mean(E) rms(E)                      time averages by the trapezoidal rule over [t0, t_end]
//                                       (a one-row result: that row's value)
//   when(E, C)                          E on the first row where C holds
//   before(E, C)                        E on the row before that one (undefined if it is the first)
//   time_when(C)                        time of the first row where C holds
//   count_nonfinite()                   NaN or infinite numbers anywhere in the result
// A metric that never becomes defined (C never holds, no rows) is NaN, written as an empty cell.
// A run that failed part-way still gets its metrics from the rows it wrote.
#include <string>
#include <vector>

#include "master/sweep/expression.hpp"

namespace rotorsim::master::sweep {

enum class MetricKind { Initial, Final, Min, Max, Mean, Rms, When, Before, TimeWhen, CountNonfinite };

struct Metric {
    std::string name;
    MetricKind kind = MetricKind::Final;
    std::vector<Expression> args;  // E, or E and C, or C
    std::string spec;              // as given
};

// Throws InputError "--metric <spec>: <what>".
Metric parse_metric(const std::string& spec);

// The metrics' values for the result CSV at `path` (NaN where undefined), in declaration order.
// Throws InputError "<path>: ..." when a metric reads a column the result does not have, or the
// file is not a result CSV.
std::vector<double> compute_metrics(const std::vector<Metric>& metrics, const std::string& path);

}  // namespace rotorsim::master::sweep
