#include "master/test_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "master/events_file.hpp"
#include "master/input_table.hpp"
#include "master/stepping/exchange.hpp"

namespace rotorsim::master {
namespace {

// What a name in an events file or a table header means, as for --set: a system connector fans
// out to every element variable it feeds; otherwise "Comp.var" / "var".
std::vector<VarId> resolve_all(const Scenario& s, const std::string& name, const std::string& where) {
    std::vector<VarId> out;
    for (const auto& [sys_name, target] : s.system_inputs)
        if (sys_name == name) out.push_back(target);
    if (out.empty()) out.push_back(resolve_variable(s, name, where));
    return out;
}

const Link* feeding_link(const Scenario& s, VarId v) {
    for (const auto& l : s.links)
        if (l.dst == v) return &l;
    return nullptr;
}

}  // namespace

std::string why_not_settable_while_stepping(const ScalarVariable& v) {
    if (v.causality == "input" && v.variability != "constant") return "";
    if (v.causality == "parameter" && v.variability == "tunable") return "";
    return fmt::format("causality \"{}\", variability \"{}\": only inputs and tunable parameters may change during "
                       "the run",
                       v.causality, v.variability);
}

TestInputs::Target& TestInputs::target(const Scenario& s, VarId v) {
    for (auto& x : targets_)
        if (x.var == v) return x;
    Target x;
    x.var = v;
    x.name = s.qualified(v);
    x.sv = &s.var(v);
    x.connected = feeding_link(s, v) != nullptr;
    targets_.push_back(std::move(x));
    return targets_.back();
}

TestInputs TestInputs::read(Scenario& s, const TestInputFiles& files) {
    TestInputs ti;
    ti.linear_ = files.linear;
    // Settable during the run, not the independent variable etc.; the message names the line.
    auto check = [&](VarId v, const std::string& where) {
        const ScalarVariable& sv = s.var(v);
        std::string why = why_not_settable_while_stepping(sv);
        if (!why.empty()) throw InputError(fmt::format("{}: {} cannot be set during the run: {}", where, s.qualified(v), why));
    };
    for (const auto& path : files.events) {
        s.input_files.push_back(path);
        for (const EventSpec& e : read_events_file(path)) {
            const std::string where = fmt::format("{}: line {}", path, e.line);
            for (VarId v : resolve_all(s, e.target, where)) {
                check(v, where);
                const ScalarVariable& sv = s.var(v);
                if (e.verb == "set") {
                    if (const Link* l = feeding_link(s, v))
                        throw InputError(fmt::format("{}: {} is fed by a connection ({}); `set` would cut it (step, "
                                                     "ramp, doublet, 3211 and sweep add to the connection's value)",
                                                     where, s.qualified(v), l->where));
                    auto val = parse_value(sv, e.value_text);
                    if (!val)
                        throw InputError(fmt::format("{}: \"{}\" is not a valid {} value for {}", where, e.value_text,
                                                     sv.type, s.qualified(v)));
                    std::string why = why_not_applicable(*val);
                    if (!why.empty()) throw InputError(fmt::format("{}: {}: {}", where, s.qualified(v), why));
                    ti.target(s, v).sets.push_back({e.time, *val});
                } else {
                    if (sv.type != "Real")
                        throw InputError(fmt::format("{}: {} adds to a Real variable; {} is {}", where, e.verb,
                                                     s.qualified(v), sv.type));
                    ti.target(s, v).signals.push_back(e.signal);
                }
            }
            ti.events_.push_back({where, e.verb, e.time, e.verb == "set" ? std::vector<double>{e.time} : e.signal.jumps()});
        }
    }
    if (!files.input.empty()) {
        s.input_files.push_back(files.input);
        InputTable table = read_input_table(files.input);
        ti.table_times_ = table.times;
        for (std::size_t c = 0; c < table.names.size(); ++c) {
            const std::string where = fmt::format("{}: line 1, column {}", files.input, c + 2);
            for (VarId v : resolve_all(s, table.names[c], where)) {
                check(v, where);
                const ScalarVariable& sv = s.var(v);
                if (const Link* l = feeding_link(s, v))
                    throw InputError(fmt::format("{}: {} is fed by a connection ({}); a table column would override it "
                                                 "(use an events file to add a test input to it)",
                                                 where, s.qualified(v), l->where));
                if (sv.type == "String") throw InputError(fmt::format("{}: {} is a String variable", where, s.qualified(v)));
                Target& x = ti.target(s, v);
                if (!x.table.empty())
                    throw InputError(fmt::format("{}: {} is already given by another column", where, x.name));
                if (!x.sets.empty())
                    throw InputError(fmt::format("{}: {} also has `set` events; the column and the events would both "
                                                 "give its value",
                                                 where, x.name));
                for (std::size_t r = 0; r < table.times.size(); ++r) {
                    const std::string& cell = table.cells[r][c];
                    auto val = parse_value(sv, cell);
                    if (!val || !why_not_applicable(*val).empty())
                        throw InputError(fmt::format("{}: line {}, column {}: \"{}\" is not a {} {} value for {}",
                                                     files.input, table.lines[r], c + 2, cell,
                                                     sv.type == "Real" ? "finite" : "valid", sv.type, x.name));
                    x.table.push_back(*val);
                    if (auto* d = std::get_if<double>(&*val)) x.table_real.push_back(*d);
                }
            }
        }
    }
    for (auto& x : ti.targets_) {
        std::stable_sort(x.sets.begin(), x.sets.end(), [](const Set& a, const Set& b) { return a.time < b.time; });
        // The value it has when nothing else gives one: the last assignment (.ssv, --set), else start.
        std::optional<Value> base;
        for (const auto& a : s.assignments)
            if (a.target == x.var) base = a.value;
        if (!base && x.sv->start) base = parse_value(*x.sv, *x.sv->start);
        if (!base && !x.connected)
            throw InputError(fmt::format("{}: {} has no start value to add the test inputs to; give it one with --set",
                                         s.file, x.name));
        if (base) x.fixed_base = *base;
    }
    ti.by_comp_.assign(s.fmus.size(), {});
    for (std::size_t i = 0; i < ti.targets_.size(); ++i) ti.by_comp_[ti.targets_[i].var.comp].push_back(i);
    return ti;
}

void TestInputs::prepare(double start, double stop, double step) {
    tol_ = 1e-9 * step;
    for (const auto& e : events_) {
        if (e.time < start - tol_ || e.time >= stop - tol_)
            throw InputError(fmt::format("{}: time {} is outside the run [{}, {}) (an input given at the stop time "
                                         "would never be applied)",
                                         e.where, e.time, start, stop));
        for (double j : e.jumps) {
            if (j >= stop - tol_) break;
            const double k = std::ceil((j - start) / step - 1e-9);
            const double on_grid = start + k * step;
            if (std::abs(on_grid - j) > tol_) {
                std::fprintf(stderr,
                             "rotorsim-master: warning: %s: %s: t=%.17g is between communication points (step %g); "
                             "the change takes effect at t=%.17g\n",
                             e.where.c_str(), e.verb.c_str(), j, step, on_grid);
                break;
            }
        }
    }
}

std::vector<VarId> TestInputs::variables() const {
    std::vector<VarId> out;
    for (const auto& x : targets_) out.push_back(x.var);
    return out;
}

Value TestInputs::value_at(const Target& x, double t, const std::function<double(std::size_t)>& delivered) const {
    Value base;
    const Set* last_set = nullptr;
    for (const auto& st : x.sets)
        if (t >= st.time - tol_) last_set = &st;
    if (!x.table_real.empty()) base = table_value(table_times_, x.table_real, t, tol_, linear_);
    else if (!x.table.empty()) base = x.table[row_at(table_times_, t, tol_)];  // Integer, Boolean: held
    else if (last_set) base = last_set->value;
    else if (x.connected) base = delivered(x.var.var);
    else base = x.fixed_base;
    if (x.signals.empty()) return base;
    double v = std::get<double>(base);
    for (const auto& sig : x.signals) v += sig.value(t, tol_);
    return v;
}

void TestInputs::apply(std::size_t comp, double t, Instance& inst,
                       const std::function<double(std::size_t)>& delivered) const {
    if (comp >= by_comp_.size()) return;
    for (std::size_t i : by_comp_[comp]) {
        const Target& x = targets_[i];
        stepping::set_value(inst, *x.sv, value_at(x, t, delivered));
    }
}

}  // namespace rotorsim::master
