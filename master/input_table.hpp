#pragma once
// The --input table (as fmusim and FMPy take them): a CSV whose first column is "time" and whose
// other columns are named after variables. This reads the text; test_inputs.hpp gives each
// column its variable and type. The sampling rules live here so they can be tested alone.
#include <cstddef>
#include <string>
#include <vector>

namespace rotorsim::master {

struct InputTable {
    std::string display;
    std::vector<std::string> names;               // the columns after "time"
    std::vector<double> times;                    // per row, non-decreasing
    std::vector<int> lines;                       // per row, its line in the file
    std::vector<std::vector<std::string>> cells;  // [row][column after time], as written
};

// Throws InputError "<display>: line L[, column C]: <what>" (C counts fields from 1, time = 1).
// Times must not decrease; a repeated time is a jump (the later row wins from that time on).
InputTable parse_input_table(const std::string& text, const std::string& display);
InputTable read_input_table(const std::string& path);

// The row in effect at t: the last row whose time is <= t + tol (a time on the grid is not missed
// by rounding), or row 0 before the table starts.
std::size_t row_at(const std::vector<double>& times, double t, double tol);
// A column's value at t. Held: the value of row_at. Linear: interpolated between row_at and the
// next row, exact at each row's time; before the first and after the last row the end value is
// held.
double table_value(const std::vector<double>& times, const std::vector<double>& values, double t, double tol,
                   bool linear);

}  // namespace rotorsim::master
