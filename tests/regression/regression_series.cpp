#include "regression_series.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rotorsim::regression {

namespace {

const char* kind_name(SeriesKind k) {
    switch (k) {
        case SeriesKind::real: return "real";
        case SeriesKind::exact: return "exact";
        case SeriesKind::text: return "text";
    }
    return "?";
}

std::string format17(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);  // 17 significant digits: reads back bit for bit
    return buf;
}

bool has_space(const std::string& s) {
    return s.empty() || std::any_of(s.begin(), s.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

// Same value for the purpose of a regression: equal, or both NaN.
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

void write_series(std::ostream& out, const std::vector<std::string>& header, const std::vector<NamedSeries>& series) {
    for (const auto& h : header) out << (h.empty() ? "#" : "# " + h) << '\n';
    for (const auto& s : series) {
        if (has_space(s.name)) throw std::runtime_error("series name with white space: '" + s.name + "'");
        out << kind_name(s.kind) << ' ' << s.name;
        if (s.kind == SeriesKind::text) {
            for (const auto& t : s.text) {
                if (has_space(t)) throw std::runtime_error("series " + s.name + ": text entry with white space: '" + t + "'");
                out << ' ' << t;
            }
        } else {
            for (double v : s.values) out << ' ' << format17(v);
        }
        out << '\n';
    }
}

std::vector<NamedSeries> read_series(std::istream& in, const std::string& what) {
    std::vector<NamedSeries> out;
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        std::string kind, name, tok;
        ls >> kind >> name;
        NamedSeries s;
        s.name = name;
        if (kind == "real") s.kind = SeriesKind::real;
        else if (kind == "exact") s.kind = SeriesKind::exact;
        else if (kind == "text") s.kind = SeriesKind::text;
        else throw std::runtime_error(what + ":" + std::to_string(lineno) + ": unknown series kind '" + kind + "'");
        if (name.empty()) throw std::runtime_error(what + ":" + std::to_string(lineno) + ": series without a name");
        while (ls >> tok) {
            if (s.kind == SeriesKind::text) {
                s.text.push_back(tok);
                continue;
            }
            char* end = nullptr;
            const double v = std::strtod(tok.c_str(), &end);
            if (end == tok.c_str() || *end != '\0')
                throw std::runtime_error(what + ":" + std::to_string(lineno) + ": series " + name + ": not a number '" + tok + "'");
            s.values.push_back(v);
        }
        out.push_back(std::move(s));
    }
    return out;
}

std::vector<NamedSeries> read_series_file(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open reference file " + path);
    return read_series(in, path);
}

Comparison compare_series(const std::vector<NamedSeries>& reference, const std::vector<NamedSeries>& actual,
                          double tolerance, std::size_t max_messages, bool allow_added,
                          const std::function<bool(const std::string&)>& is_residual) {
    Comparison c;
    auto note = [&](std::string m) {
        ++c.mismatches;
        if (c.messages.size() < max_messages) c.messages.push_back(std::move(m));
    };
    std::map<std::string, const NamedSeries*> by_name;
    for (const auto& a : actual) {
        if (!by_name.emplace(a.name, &a).second) note("series " + a.name + " computed twice");
    }
    std::map<std::string, bool> seen;
    for (const auto& r : reference) {
        seen[r.name] = true;
        const auto it = by_name.find(r.name);
        if (it == by_name.end()) {
            note("series " + r.name + " is in the reference but no longer computed");
            continue;
        }
        const NamedSeries& a = *it->second;
        if (a.kind != r.kind) {
            note("series " + r.name + ": kind " + kind_name(a.kind) + ", reference " + kind_name(r.kind));
            continue;
        }
        if (r.kind == SeriesKind::text) {
            if (a.text.size() != r.text.size())
                note("series " + r.name + ": " + std::to_string(a.text.size()) + " entries, reference " +
                     std::to_string(r.text.size()));
            for (std::size_t i = 0; i < std::min(a.text.size(), r.text.size()); ++i) {
                ++c.compared;
                if (a.text[i] != r.text[i])
                    note(r.name + "[" + std::to_string(i) + "]: '" + a.text[i] + "', reference '" + r.text[i] + "'");
            }
            continue;
        }
        if (a.values.size() != r.values.size())
            note("series " + r.name + ": " + std::to_string(a.values.size()) + " entries, reference " +
                 std::to_string(r.values.size()));
        // The scale s of the series: its largest finite magnitude. The tolerance of an entry is
        // tol * max(|b|, s), not tol * |b|: an entry that is zero (or tiny by cancellation) in a
        // series of order 1 -- a lateral velocity of exactly 0 among other velocities, an A-matrix
        // coupling term that vanishes in hover -- carries the round-off of the series' magnitude,
        // and a purely relative test would demand that it stay exactly zero.
        double scale = 0;
        for (double b : r.values)
            if (std::isfinite(b)) scale = std::max(scale, std::abs(b));
        for (std::size_t i = 0; i < std::min(a.values.size(), r.values.size()); ++i) {
            ++c.compared;
            const double av = a.values[i], bv = r.values[i];
            const std::string where = r.name + "[" + std::to_string(i) + "]";
            if (r.kind == SeriesKind::exact || !std::isfinite(av) || !std::isfinite(bv)) {
                if (!same(av, bv)) note(where + ": " + format17(av) + ", reference " + format17(bv));
                continue;
            }
            if (r.kind == SeriesKind::real && is_residual && is_residual(r.name)) {
                if (!(std::abs(av) <= kResidualGrowth * std::max(scale, kResidualFloor)))
                    note(where + ": residual " + format17(av) + " is more than " + format17(kResidualGrowth) +
                         " times max(the reference series' largest " + format17(scale) + ", " +
                         format17(kResidualFloor) + ")");
                continue;
            }
            const double bound = std::max(std::abs(bv), scale);
            const double rel = bound > 0 ? std::abs(av - bv) / bound : (av == bv ? 0.0 : INFINITY);
            if (rel > c.worst_relative) {
                c.worst_relative = rel;
                c.worst_where = where;
            }
            if (!(std::abs(av - bv) <= tolerance * bound))
                note(where + ": " + format17(av) + ", reference " + format17(bv) + " (difference " + format17(av - bv) +
                     ", " + format17(rel) + " of max(|reference|, series scale " + format17(scale) + "))");
        }
    }
    for (const auto& a : actual)
        if (!seen.count(a.name) && !allow_added) note("series " + a.name + " is computed but not in the reference (added)");
    return c;
}

}  // namespace rotorsim::regression
