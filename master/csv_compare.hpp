#pragma once
// Regression check of a result CSV against a reference CSV: same time grid, every reference
// column present, every value within atol + rtol*|reference|. Reports the first difference
// (row by row, columns in reference order), which is what a CI log reader needs.
#include <optional>
#include <string>
#include <vector>

namespace rotorsim::master {

struct CsvTable {
    std::vector<std::string> columns;            // including the first ("time")
    std::vector<std::vector<std::string>> rows;  // raw fields
};

// Throws InputError "<display>: line N: <what>" on malformed CSV.
CsvTable read_csv(const std::string& path, const std::string& display = {});
CsvTable parse_csv(const std::string& text, const std::string& display);

struct CompareResult {
    bool ok = true;
    std::string message;  // "<element>: <what>" for the first difference, empty when ok
};

CompareResult compare_csv(const CsvTable& result, const CsvTable& reference, double rtol, double atol);

}  // namespace rotorsim::master
