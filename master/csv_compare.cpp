#include "master/csv_compare.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>

#include <fmt/format.h>

#include "master/lexical.hpp"
#include "master/model_description.hpp"

namespace rotorsim::master {
namespace {

// One CSV record (RFC 4180 quoting) starting at `pos`; advances pos past the line end.
bool next_record(const std::string& t, std::size_t& pos, std::vector<std::string>& out, int& line,
                 const std::string& display) {
    out.clear();
    if (pos >= t.size()) return false;
    std::string field;
    bool quoted = false, in_quotes = false;
    int start_line = line;
    for (;;) {
        if (pos >= t.size()) {
            if (in_quotes) throw InputError(fmt::format("{}: line {}: unterminated quoted field", display, start_line));
            out.push_back(field);
            return true;
        }
        char c = t[pos++];
        if (in_quotes) {
            if (c == '"') {
                if (pos < t.size() && t[pos] == '"') {
                    field += '"';
                    ++pos;
                } else {
                    in_quotes = false;
                }
            } else {
                if (c == '\n') ++line;
                field += c;
            }
        } else if (c == '"' && field.empty() && !quoted) {
            in_quotes = quoted = true;
        } else if (c == ',') {
            out.push_back(field);
            field.clear();
            quoted = false;
        } else if (c == '\n' || c == '\r') {
            if (c == '\r' && pos < t.size() && t[pos] == '\n') ++pos;
            ++line;
            out.push_back(field);
            return true;
        } else {
            field += c;
        }
    }
}

std::optional<double> number(const std::string& s) {
    if (auto d = parse_xs_double(s)) return d;
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
    if (s == "nan" || s == "-nan") return NAN;
    return std::nullopt;
}

}  // namespace

CsvTable parse_csv(const std::string& text, const std::string& display) {
    CsvTable t;
    std::size_t pos = 0;
    int line = 1;
    std::vector<std::string> rec;
    if (!next_record(text, pos, rec, line, display) || rec.empty() || rec[0].empty())
        throw InputError(display + ": line 1: no header (expected \"time,...\")");
    t.columns = rec;
    while (next_record(text, pos, rec, line, display)) {
        if (rec.size() == 1 && rec[0].empty()) continue;  // blank line (e.g. final newline)
        if (rec.size() != t.columns.size())
            throw InputError(fmt::format("{}: line {}: {} fields, header has {}", display, line - 1, rec.size(),
                                         t.columns.size()));
        t.rows.push_back(rec);
    }
    return t;
}

CsvTable read_csv(const std::string& path, const std::string& display) {
    std::string name = display.empty() ? path : display;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(name + ": cannot open file");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return parse_csv(text, name);
}

CompareResult compare_csv(const CsvTable& result, const CsvTable& reference, double rtol, double atol) {
    CompareResult r;
    auto fail = [&](std::string msg) {
        r.ok = false;
        r.message = std::move(msg);
        return r;
    };
    std::map<std::string, std::size_t> col;
    for (std::size_t i = 0; i < result.columns.size(); ++i) col.emplace(result.columns[i], i);
    for (const auto& c : reference.columns)
        if (!col.count(c)) return fail(fmt::format("column \"{}\": missing (present in the reference)", c));
    if (result.columns.empty() || result.columns[0] != reference.columns[0])
        return fail(fmt::format("column \"{}\": the first column differs from the reference's \"{}\"",
                                result.columns.empty() ? "" : result.columns[0], reference.columns[0]));
    if (result.rows.size() != reference.rows.size())
        return fail(fmt::format("time grid: {} rows, the reference has {}", result.rows.size(), reference.rows.size()));
    for (std::size_t row = 0; row < reference.rows.size(); ++row) {
        const auto& ref = reference.rows[row];
        const auto& res = result.rows[row];
        auto t_ref = number(ref[0]);
        auto t_res = number(res[0]);
        if (!t_ref || !t_res) return fail(fmt::format("time grid: row {}: time is not a number", row + 1));
        // The grid itself must match tightly; the tolerances are for values.
        if (std::abs(*t_res - *t_ref) > 1e-9 * std::max(1.0, std::abs(*t_ref)))
            return fail(fmt::format("time grid: row {}: time {} vs reference {}", row + 1, *t_res, *t_ref));
        for (std::size_t c = 1; c < reference.columns.size(); ++c) {
            const std::string& name = reference.columns[c];
            const std::string& a = res[col[name]];
            const std::string& b = ref[c];
            auto x = number(a), y = number(b);
            if (x && y) {
                if (std::isnan(*x) && std::isnan(*y)) continue;
                if (*x == *y) continue;  // equal infinities
                double diff = std::abs(*x - *y);
                double tol = atol + rtol * std::abs(*y);
                if (!(diff <= tol))
                    return fail(fmt::format("column \"{}\": at time {}: {} vs reference {} (difference {:.6g} > "
                                            "tolerance {:.6g} = atol {} + rtol {} * |reference|)",
                                            name, *t_ref, *x, *y, diff, tol, atol, rtol));
            } else if (a != b) {
                return fail(fmt::format("column \"{}\": at time {}: \"{}\" vs reference \"{}\"", name, *t_ref, a, b));
            }
        }
    }
    return r;
}

}  // namespace rotorsim::master
