// libFuzzer target: the --input table (master/input_table.hpp parse_input_table) and its
// sampling: a parsed table has non-decreasing finite times, a cell per column on every row, and
// row_at/table_value stay inside it at any time.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "master/input_table.hpp"
#include "master/lexical.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        InputTable t = parse_input_table(text, "fuzz.csv");
        if (t.times.size() != t.cells.size() || t.times.size() != t.lines.size()) std::abort();
        for (std::size_t r = 0; r < t.times.size(); ++r) {
            if (!std::isfinite(t.times[r]) || (r > 0 && t.times[r] < t.times[r - 1])) std::abort();
            if (t.cells[r].size() != t.names.size()) std::abort();
        }
        if (t.times.empty()) return 0;
        // Each column as numbers where its cells are numbers (as test_inputs.hpp reads a Real column).
        for (std::size_t c = 0; c < t.names.size(); ++c) {
            std::vector<double> values;
            for (const auto& row : t.cells) {
                auto v = parse_xs_double(row[c]);
                if (!v || !std::isfinite(*v)) break;
                values.push_back(*v);
            }
            if (values.size() != t.times.size()) continue;
            const double first = t.times.front(), last = t.times.back();
            for (double x : {first - 1, first, 0.5 * (first + last), last, last + 1}) {
                std::size_t r = row_at(t.times, x, 1e-9);
                if (r >= t.times.size()) std::abort();
                for (bool linear : {false, true}) {
                    double v = table_value(t.times, values, x, 1e-9, linear);
                    (void)v;  // may be inf only if two finite values overflow in the interpolation
                }
            }
        }
    } catch (const InputError&) {
    }
    return 0;
}
