#include "master/input_table.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <iterator>
#include <set>

#include <fmt/format.h>

#include "master/lexical.hpp"
#include "master/model_description.hpp"

namespace rotorsim::master {
namespace {

// The fields of one line: comma-separated, a field may be double-quoted ("" is a quote inside).
// A quoted field cannot span lines (no name or number needs one).
std::vector<std::string> split_fields(const std::string& line, const std::string& where) {
    std::vector<std::string> out;
    std::string field;
    std::size_t i = 0;
    for (;;) {
        field.clear();
        while (i < line.size() && line[i] == ' ') ++i;
        if (i < line.size() && line[i] == '"') {
            for (++i;; ++i) {
                if (i >= line.size())
                    throw InputError(fmt::format("{}, column {}: unterminated quoted field", where, out.size() + 1));
                if (line[i] == '"') {
                    if (i + 1 < line.size() && line[i + 1] == '"') {
                        field += '"';
                        ++i;
                    } else {
                        ++i;
                        break;
                    }
                } else {
                    field += line[i];
                }
            }
            while (i < line.size() && line[i] == ' ') ++i;
            if (i < line.size() && line[i] != ',')
                throw InputError(fmt::format("{}, column {}: text after a quoted field", where, out.size() + 1));
        } else {
            while (i < line.size() && line[i] != ',') field += line[i++];
            while (!field.empty() && field.back() == ' ') field.pop_back();
        }
        out.push_back(field);
        if (i >= line.size()) return out;
        ++i;  // the comma
    }
}

}  // namespace

InputTable parse_input_table(const std::string& text, const std::string& display) {
    InputTable t;
    t.display = display;
    std::size_t pos = 0;
    int line = 0;
    bool header = true;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        std::string s = text.substr(pos, end - pos);
        pos = end + 1;
        ++line;
        if (!s.empty() && s.back() == '\r') s.pop_back();
        if (s.find_first_not_of(" \t") == std::string::npos) continue;  // blank lines (a final newline)
        const std::string where = fmt::format("{}: line {}", display, line);
        auto fields = split_fields(s, where);
        if (header) {
            if (fields[0] != "time")
                throw InputError(fmt::format("{}, column 1: the first column must be \"time\", not \"{}\"", where, fields[0]));
            std::set<std::string> seen;
            for (std::size_t c = 1; c < fields.size(); ++c) {
                if (fields[c].empty()) throw InputError(fmt::format("{}, column {}: empty column name", where, c + 1));
                if (!seen.insert(fields[c]).second || fields[c] == "time")
                    throw InputError(fmt::format("{}, column {}: column \"{}\" appears twice", where, c + 1, fields[c]));
            }
            if (fields.size() < 2) throw InputError(where + ": no columns after \"time\"");
            t.names.assign(fields.begin() + 1, fields.end());
            header = false;
            continue;
        }
        if (fields.size() != t.names.size() + 1)
            throw InputError(fmt::format("{}: {} fields, the header has {}", where, fields.size(), t.names.size() + 1));
        auto time = parse_xs_double(fields[0]);
        if (!time || !std::isfinite(*time))
            throw InputError(fmt::format("{}, column 1: \"{}\" is not a finite time", where, fields[0]));
        if (!t.times.empty() && *time < t.times.back())
            throw InputError(fmt::format("{}, column 1: time {} is before the previous row's {} (times must not decrease)",
                                         where, *time, t.times.back()));
        t.times.push_back(*time);
        t.lines.push_back(line);
        t.cells.emplace_back(fields.begin() + 1, fields.end());
    }
    if (header) throw InputError(display + ": line 1: no header (expected \"time,<variable>,...\")");
    if (t.times.empty()) throw InputError(display + ": no rows after the header");
    return t;
}

InputTable read_input_table(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string text;
    try {  // a folder opens, then fails on the first read (libstdc++ throws from underflow)
        if (in) text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    } catch (const std::exception&) {
        in.setstate(std::ios::badbit);
    }
    if (!in || in.bad()) throw InputError(path + ": cannot read the input file");
    return parse_input_table(text, path);
}

std::size_t row_at(const std::vector<double>& times, double t, double tol) {
    // upper_bound: past every row with time <= t + tol, so of repeated times the last one wins.
    auto it = std::upper_bound(times.begin(), times.end(), t + tol);
    return it == times.begin() ? 0 : static_cast<std::size_t>(it - times.begin()) - 1;
}

double table_value(const std::vector<double>& times, const std::vector<double>& values, double t, double tol,
                   bool linear) {
    const std::size_t k = row_at(times, t, tol);
    if (!linear || k + 1 >= times.size() || t <= times[k]) return values[k];
    // k + 1 is later than t + tol, so times[k + 1] > times[k]: no division by zero.
    const double f = (t - times[k]) / (times[k + 1] - times[k]);
    return values[k] + f * (values[k + 1] - values[k]);
}

}  // namespace rotorsim::master
