#include "master/sweep/metrics.hpp"

#include <charconv>
#include <cstdlib>
#include <string_view>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "master/model_description.hpp"  // InputError

namespace rotorsim::master::sweep {

namespace {

struct KindName {
    const char* name;
    MetricKind kind;
    int arity;
};
const KindName kKinds[] = {
    {"initial", MetricKind::Initial, 1}, {"final", MetricKind::Final, 1},   {"min", MetricKind::Min, 1},
    {"max", MetricKind::Max, 1},         {"mean", MetricKind::Mean, 1},     {"rms", MetricKind::Rms, 1},
    {"when", MetricKind::When, 2},       {"before", MetricKind::Before, 2}, {"time_when", MetricKind::TimeWhen, 1},
    {"count_nonfinite", MetricKind::CountNonfinite, 0},
};

// Splits "a, f(b, c), d" at the top-level commas (brackets and backquoted names kept whole).
std::vector<std::string> split_arguments(const std::string& s) {
    std::vector<std::string> out;
    int depth = 0;
    bool quoted = false;
    std::string cur;
    for (char c : s) {
        if (c == '`') quoted = !quoted;
        if (!quoted && (c == '(' || c == '[')) ++depth;
        if (!quoted && (c == ')' || c == ']')) --depth;
        if (!quoted && depth == 0 && c == ',') {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

std::string trim(const std::string& s) {
    auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool truth(double x) { return x != 0 && !std::isnan(x); }

// One CSV record (a quoted field may span lines). False at the end of the file.
bool read_record(std::FILE* f, std::vector<std::string>& fields, std::string& line) {
    fields.clear();
    std::string field;
    bool in_quotes = false, any = false;
    int c;
    while ((c = getc_unlocked(f)) != EOF) {
        any = true;
        char ch = static_cast<char>(c);
        if (in_quotes) {
            if (ch == '"') {
                int next = getc_unlocked(f);
                if (next == '"') field += '"';
                else {
                    in_quotes = false;
                    if (next != EOF) std::ungetc(next, f);
                }
            } else {
                field += ch;
            }
        } else if (ch == '"') {
            in_quotes = true;
        } else if (ch == ',') {
            fields.push_back(std::move(field));
            field.clear();
        } else if (ch == '\n') {
            break;
        } else if (ch != '\r') {
            field += ch;
        }
    }
    if (!any) return false;
    fields.push_back(std::move(field));
    (void)line;
    return true;
}

double to_number(const std::string& s, bool& numeric) {
    double v = NAN;
    const char* b = s.data();
    const char* e = b + s.size();
    auto r = std::from_chars(b, e, v);
    numeric = r.ec == std::errc() && r.ptr == e && !s.empty();
    if (!numeric) {
        // fmt writes "nan"/"inf"/"-inf"; from_chars reads them too, so anything else is text.
        return NAN;
    }
    return v;
}

// The running value of one metric.
struct Accumulator {
    const Metric* m;
    std::vector<std::vector<int>> columns;  // per argument: its names' column indices
    double value = NAN;
    bool done = false;
    double prev_value = NAN;  // before(): E on the previous row
    bool have_prev = false;
    double integral = 0, t_first = NAN, t_prev = NAN, e_prev = NAN;
    std::size_t rows = 0, nonfinite = 0;
};

double eval(const Expression& e, const std::vector<int>& cols, const std::vector<double>& row, std::vector<double>& scratch) {
    scratch.resize(cols.size());
    for (std::size_t i = 0; i < cols.size(); ++i) scratch[i] = row[static_cast<std::size_t>(cols[i])];
    return e.evaluate(scratch.data());
}

}  // namespace

Metric parse_metric(const std::string& spec) {
    const std::string where = "--metric " + spec;
    auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError(where + ": expected NAME=FUNCTION(...), e.g. peak_roll=max(abs(heli.roll))");
    Metric m;
    m.spec = spec;
    m.name = trim(spec.substr(0, eq));
    for (char c : m.name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'))
            throw InputError(where + ": the name \"" + m.name + "\" may use letters, digits, '_' and '.' only");
    std::string call = trim(spec.substr(eq + 1));
    auto open = call.find('(');
    if (open == std::string::npos || call.back() != ')')
        throw InputError(where + ": expected FUNCTION(...) after '='");
    std::string fname = trim(call.substr(0, open));
    const KindName* k = nullptr;
    for (const auto& x : kKinds)
        if (fname == x.name) k = &x;
    if (!k)
        throw InputError(where + ": unknown function \"" + fname +
                         "\" (initial, final, min, max, mean, rms, when, before, time_when, count_nonfinite)");
    m.kind = k->kind;
    std::string inner = call.substr(open + 1, call.size() - open - 2);
    std::vector<std::string> args = trim(inner).empty() ? std::vector<std::string>{} : split_arguments(inner);
    if (static_cast<int>(args.size()) != k->arity)
        throw InputError(fmt::format("{}: {}() takes {} argument{}", where, fname, k->arity, k->arity == 1 ? "" : "s"));
    for (const auto& a : args) m.args.push_back(Expression::parse(trim(a), where));
    return m;
}

std::vector<double> compute_metrics(const std::vector<Metric>& metrics, const std::string& path) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!f) throw InputError(path + ": cannot open the run's result");
    std::vector<std::string> fields;
    std::string scratch_line;
    if (!read_record(f.get(), fields, scratch_line) || fields.empty() || fields[0] != "time")
        throw InputError(path + ": not a result CSV (no header starting with \"time\")");
    std::map<std::string, int> column;
    for (std::size_t i = 0; i < fields.size(); ++i) column.emplace(fields[i], static_cast<int>(i));

    std::vector<Accumulator> acc;
    for (const auto& m : metrics) {
        Accumulator a;
        a.m = &m;
        for (const auto& e : m.args) {
            std::vector<int> cols;
            for (const auto& n : e.names()) {
                auto it = column.find(n);
                if (it == column.end())
                    throw InputError(fmt::format("--metric {}: the result has no column \"{}\"", m.spec, n));
                cols.push_back(it->second);
            }
            a.columns.push_back(std::move(cols));
        }
        acc.push_back(std::move(a));
    }

    const std::size_t width = fields.size();
    // Only the columns the metrics read are converted (a ship landing has 155 columns and 19001
    // rows; the metrics read a dozen); count_nonfinite() looks at every field's first characters.
    std::vector<char> needed(width, 0);
    needed[0] = 1;
    bool count_nonfinite = false;
    for (const auto& a : acc) {
        for (const auto& cols : a.columns)
            for (int c : cols) needed[static_cast<std::size_t>(c)] = 1;
        count_nonfinite |= a.m->kind == MetricKind::CountNonfinite;
    }
    std::vector<double> row(width, NAN), scratch;
    std::vector<std::string_view> views;
    std::size_t line = 1;
    char* buf = nullptr;
    std::size_t cap = 0;
    struct FreeLine {
        char*& p;
        ~FreeLine() { std::free(p); }
    } free_line{buf};
    for (;;) {
        std::size_t nonfinite = 0;
        ssize_t len = ::getline(&buf, &cap, f.get());
        if (len < 0) break;
        ++line;
        std::string_view text(buf, static_cast<std::size_t>(len));
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
        if (text.empty()) continue;  // a final empty line
        if (text.find('"') != std::string_view::npos) {
            // A quoted text field (it may hold commas or line breaks): the careful reader, from the
            // start of this record.
            std::fseek(f.get(), -static_cast<long>(len), SEEK_CUR);
            read_record(f.get(), fields, scratch_line);
            if (fields.size() != width)
                throw InputError(fmt::format("{}: line {}: {} fields, the header has {}", path, line, fields.size(), width));
            for (std::size_t i = 0; i < width; ++i) {
                bool numeric = false;
                row[i] = to_number(fields[i], numeric);
                if (numeric && !std::isfinite(row[i])) ++nonfinite;
            }
        } else {
            views.clear();
            std::size_t start = 0;
            for (;;) {
                std::size_t comma = text.find(',', start);
                views.push_back(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
                if (comma == std::string_view::npos) break;
                start = comma + 1;
            }
            if (views.size() != width)
                throw InputError(fmt::format("{}: line {}: {} fields, the header has {}", path, line, views.size(), width));
            for (std::size_t i = 0; i < width; ++i) {
                std::string_view v = views[i];
                if (needed[i]) {
                    double x = NAN;
                    auto r = std::from_chars(v.data(), v.data() + v.size(), x);
                    row[i] = (r.ec == std::errc() && r.ptr == v.data() + v.size() && !v.empty()) ? x : NAN;
                    if (!std::isfinite(row[i]) && r.ec == std::errc() && !v.empty()) ++nonfinite;
                } else if (count_nonfinite && !v.empty()) {
                    // fmt writes non-finite numbers as nan, -nan, inf, -inf (an unquoted text field
                    // spelt so is counted too, as the careful reader would).
                    std::string_view u = v[0] == '-' || v[0] == '+' ? v.substr(1) : v;
                    if (u == "nan" || u == "inf") ++nonfinite;
                }
            }
        }
        const double t = row[0];
        for (auto& a : acc) {
            const Metric& m = *a.m;
            ++a.rows;
            switch (m.kind) {
            case MetricKind::Initial:
                if (a.rows == 1) a.value = eval(m.args[0], a.columns[0], row, scratch);
                break;
            case MetricKind::Final: a.value = eval(m.args[0], a.columns[0], row, scratch); break;
            case MetricKind::Min:
            case MetricKind::Max: {
                double v = eval(m.args[0], a.columns[0], row, scratch);
                // NaN anywhere makes the extreme NaN: a NaN in the result must not hide.
                if (a.rows == 1 || std::isnan(v)) a.value = v;
                else if (!std::isnan(a.value))
                    a.value = m.kind == MetricKind::Min ? std::min(a.value, v) : std::max(a.value, v);
                break;
            }
            case MetricKind::Mean:
            case MetricKind::Rms: {
                double v = eval(m.args[0], a.columns[0], row, scratch);
                if (m.kind == MetricKind::Rms) v *= v;
                if (a.rows == 1) a.t_first = t;
                else a.integral += 0.5 * (v + a.e_prev) * (t - a.t_prev);
                a.e_prev = v;
                a.t_prev = t;
                break;
            }
            case MetricKind::When:
            case MetricKind::Before: {
                if (a.done) break;
                double v = eval(m.args[0], a.columns[0], row, scratch);
                if (truth(eval(m.args[1], a.columns[1], row, scratch))) {
                    a.value = m.kind == MetricKind::When ? v : (a.have_prev ? a.prev_value : NAN);
                    a.done = true;
                }
                a.prev_value = v;
                a.have_prev = true;
                break;
            }
            case MetricKind::TimeWhen:
                if (!a.done && truth(eval(m.args[0], a.columns[0], row, scratch))) {
                    a.value = t;
                    a.done = true;
                }
                break;
            case MetricKind::CountNonfinite: a.nonfinite += nonfinite; break;
            }
        }
    }
    std::vector<double> out;
    for (auto& a : acc) {
        switch (a.m->kind) {
        case MetricKind::Mean:
        case MetricKind::Rms:
            if (a.rows == 1) a.value = a.e_prev;
            else if (a.rows > 1) a.value = a.integral / (a.t_prev - a.t_first);
            if (a.m->kind == MetricKind::Rms) a.value = std::sqrt(a.value);
            break;
        case MetricKind::CountNonfinite: a.value = static_cast<double>(a.nonfinite); break;
        default: break;
        }
        out.push_back(a.value);
    }
    return out;
}

}  // namespace rotorsim::master::sweep
