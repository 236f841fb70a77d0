#pragma once
// Named series of numbers or strings, their text format and their comparison, for the
// refactor regression references (issue 10; see regression_cases.hpp). Nothing here knows the
// helicopter model: this file pair must NOT need changing when the model is refactored.
//
// Reference file format (diff-friendly: one series per line, `#` starts a comment line):
//   real  <name> v1 v2 ...   doubles, written with 17 significant digits (round-trip exact)
//   exact <name> v1 v2 ...   flags and integers: must be equal
//   text  <name> s1 s2 ...   strings without white space (names, causalities): must be equal
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace rotorsim::regression {

enum class SeriesKind { real, exact, text };

struct NamedSeries {
    SeriesKind kind = SeriesKind::real;
    std::string name;                // no white space
    std::vector<double> values;      // real, exact
    std::vector<std::string> text;   // text

    static NamedSeries real(std::string name, std::vector<double> v) { return {SeriesKind::real, std::move(name), std::move(v), {}}; }
    static NamedSeries exact(std::string name, std::vector<double> v) { return {SeriesKind::exact, std::move(name), std::move(v), {}}; }
    static NamedSeries strings(std::string name, std::vector<std::string> s) {
        return {SeriesKind::text, std::move(name), {}, std::move(s)};
    }
};

// Writes `header` (each line prefixed with "# ") and then the series, one a line.
void write_series(std::ostream& out, const std::vector<std::string>& header, const std::vector<NamedSeries>& series);
// Reads what write_series wrote (comments skipped). Throws std::runtime_error naming the line.
std::vector<NamedSeries> read_series(std::istream& in, const std::string& what);
std::vector<NamedSeries> read_series_file(const std::string& path);

// Relative tolerance of `real` series (issue 10: "to 1e-12 relative").
inline constexpr double kRelativeTolerance = 1e-12;

struct Comparison {
    std::size_t compared = 0;           // entries compared
    std::size_t mismatches = 0;         // entries (or whole series) that differ
    double worst_relative = 0;          // largest |a - b| / max(|b|, s) over the real entries
    std::string worst_where;            // its series and index
    std::vector<std::string> messages;  // the first mismatches: series, index, both values
    bool ok() const { return mismatches == 0; }
};

// How far a residual series (what an iteration left over: pure round-off of the equations it drives
// to zero) may grow and still count as the same converged result: its entries are compared by
// magnitude, |a| <= kResidualGrowth * max(the reference series' largest magnitude, kResidualFloor),
// not by value. The floor: the residuals are of equations whose terms are of order 1-100 (SI
// accelerations, the trim's weighted residuals), whose round-off is 1e-16-1e-14; 1e-14 is about
// 50 ulp of 1 and 1e-4 of the trims' tolerance (1e-10), so a residual under it says nothing.
inline constexpr double kResidualGrowth = 10.0;
inline constexpr double kResidualFloor = 1e-14;

// Compares `actual` with `reference` by series name. Every reference series must be present with
// the same kind and length, and no series may be added unless `allow_added` (an FMU may gain
// outputs in a refactor; it may not lose, rename or renumber one). real: |a - b| <= tol * max(|b|, s), with s
// the largest finite magnitude in the reference series; NaN matches only NaN, infinities only
// themselves. exact and text: equal. Real series for which `is_residual(name)` holds are compared
// by magnitude instead (kResidualGrowth). At most `max_messages` messages are kept.
Comparison compare_series(const std::vector<NamedSeries>& reference, const std::vector<NamedSeries>& actual,
                          double tolerance = kRelativeTolerance, std::size_t max_messages = 20,
                          bool allow_added = false,
                          const std::function<bool(const std::string&)>& is_residual = {});

}  // namespace rotorsim::regression
