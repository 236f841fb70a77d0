#include "master/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "master/lexical.hpp"
#include "master/ssp_reader.hpp"
#include "master/zip_extract.hpp"

namespace rotorsim::master {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::optional<std::size_t> find_var(const ModelDescription& md, const std::string& name) {
    const ScalarVariable* v = md.find(name);
    if (!v) return std::nullopt;
    return md.index_of(v) - 1;
}

// Split "Comp.var" when component names may contain dots: the longest component name that is a
// prefix followed by '.' wins (ssp-facts.md section 4: never split names on the first dot).
std::optional<std::pair<std::size_t, std::string>> split_qualified(const Scenario& s, const std::string& q) {
    std::optional<std::pair<std::size_t, std::string>> best;
    std::size_t best_len = 0;
    for (std::size_t i = 0; i < s.names.size(); ++i) {
        const std::string& n = s.names[i];
        if (q.size() > n.size() + 1 && q.compare(0, n.size(), n) == 0 && q[n.size()] == '.' && n.size() >= best_len) {
            best = std::make_pair(i, q.substr(n.size() + 1));
            best_len = n.size();
        }
    }
    return best;
}

VarId resolve_name(const Scenario& s, const std::string& q, const std::string& context) {
    return resolve_variable(s, q, s.file + ": " + context);
}

void record_outputs(Scenario& s) {
    for (std::size_t c = 0; c < s.fmus.size(); ++c)
        for (const auto& od : s.fmus[c]->md().outputs) {
            VarId v{c, od.index - 1};
            s.columns.push_back({s.qualified(v), v});
        }
}

// Connector kinds seen from inside the system (ssp-facts.md section 6): which
// (owner, kind) may feed which. 'S' = the system's own connector, 'E' = a child element's.
bool allowed(char so, const std::string& sk, char dO, const std::string& dk) {
    static const std::set<std::string> table{
        "S.parameter>S.calculatedParameter", "S.parameter>S.output",   "S.parameter>E.parameter",
        "S.parameter>E.input",               "S.input>S.output",       "S.input>E.input",
        "E.calculatedParameter>E.parameter", "E.calculatedParameter>E.input",
        "E.calculatedParameter>S.calculatedParameter", "E.calculatedParameter>S.output",
        "E.output>E.input",                  "E.output>S.output"};
    return table.count(std::string(1, so) + "." + sk + ">" + std::string(1, dO) + "." + dk) != 0;
}

struct End {
    bool system = false;        // the system's own connector
    std::size_t comp = 0;       // element index when !system
    const SspConnector* conn = nullptr;
    std::optional<std::size_t> var;  // FMU variable (element ends)
    std::string label;               // "A.y" for messages
};

}  // namespace

std::string Scenario::qualified(const VarId& v) const {
    return is_system ? names[v.comp] + "." + var(v).name : var(v).name;
}

VarId resolve_variable(const Scenario& s, const std::string& q, const std::string& where) {
    if (!s.is_system) {
        auto i = find_var(s.fmus[0]->md(), q);
        if (!i) throw InputError(fmt::format("{}: no variable \"{}\"", where, q));
        return {0, *i};
    }
    auto sp = split_qualified(s, q);
    if (!sp)
        throw InputError(fmt::format("{}: \"{}\" does not start with a component name followed by '.'", where, q));
    auto i = find_var(s.fmus[sp->first]->md(), sp->second);
    if (!i)
        throw InputError(fmt::format("{}: component \"{}\" ({}) has no variable \"{}\"", where, s.names[sp->first],
                                     s.fmus[sp->first]->display(), sp->second));
    return {sp->first, *i};
}

std::optional<Value> parse_value(const ScalarVariable& v, const std::string& text) {
    if (v.type == "Real") {
        if (auto d = parse_xs_double(text)) return Value{*d};
    } else if (v.type == "Integer" || v.type == "Enumeration") {
        if (auto i = parse_xs_int(text)) return Value{*i};
    } else if (v.type == "Boolean") {
        if (auto b = parse_xs_boolean(text)) return Value{*b};
    } else if (v.type == "String") {
        return Value{text};
    }
    return std::nullopt;
}

std::string why_not_applicable(const Value& value) {
    if (const double* d = std::get_if<double>(&value); d && !std::isfinite(*d))
        return fmt::format("{} is not a finite number (refused: it would make the results NaN)", *d);
    return "";
}

std::string why_not_settable(const ScalarVariable& v) {
    if (v.causality == "independent") return "the independent variable cannot be set";
    if (v.variability == "constant") return "it is a constant";
    if (v.causality == "input") return "";
    if (v.initial == "exact" || v.initial == "approx") return "";
    return fmt::format("causality \"{}\", initial \"{}\": its value is calculated by the FMU", v.causality, v.initial);
}

Scenario load_fmu_scenario(const std::string& fmu_path, TempDir& tmp) {
    Scenario s;
    s.file = fmu_path;
    s.fmus.push_back(
        std::make_unique<Fmu>(fmu_path, tmp.make_subdir(fs::path(fmu_path).stem().string()), fmu_path, &tmp.budget()));
    const auto& md = s.fmus[0]->md();
    s.names.push_back(md.co_simulation->model_identifier);
    s.input_files.push_back(fmu_path);
    s.start = md.default_experiment.start_time;
    s.stop = md.default_experiment.stop_time;
    s.step = md.default_experiment.step_size;
    s.tolerance = md.default_experiment.tolerance;
    record_outputs(s);
    return s;
}

Scenario load_ssp_scenario(const std::string& path, TempDir& tmp) {
    Scenario s;
    s.file = path;
    s.is_system = true;
    std::string ssd_path = path, confine, prefix_display;
    if (ends_with(path, ".ssp")) {
        std::string dir = tmp.make_subdir("ssp");
        extract_zip(path, dir, path, tmp.budget());
        ssd_path = dir + "/SystemStructure.ssd";
        if (!fs::is_regular_file(fs::symlink_status(ssd_path)))
            throw InputError(path + ": SystemStructure.ssd: missing at the archive root");
        confine = dir;
        prefix_display = path + ": ";
    }
    const std::string ssd_display = prefix_display.empty() ? path : prefix_display + "SystemStructure.ssd";
    SspSystem sys = read_ssd(ssd_path, ssd_display, confine);
    s.input_files.push_back(path);
    if (confine.empty()) {  // an .ssp's members are in the temporary folder: nothing to protect
        for (const auto& c : sys.components) s.input_files.push_back(c.path);
        s.input_files.insert(s.input_files.end(), sys.parameter_files.begin(), sys.parameter_files.end());
    }
    s.file = ssd_display;
    s.system_name = sys.system_name;
    s.start = sys.start;
    s.stop = sys.stop;
    s.step = sys.step;

    for (const auto& c : sys.components) {
        std::string display = prefix_display.empty() ? c.path : prefix_display + c.source;
        s.names.push_back(c.name);
        s.fmus.push_back(std::make_unique<Fmu>(c.path, tmp.make_subdir(c.name), display, &tmp.budget()));
    }

    // Each component connector must name one variable whose causality equals the kind.
    auto where_conn = [&](const std::string& owner, const SspConnector& k) {
        return fmt::format("{}: Connector \"{}.{}\" (line {})", s.file, owner, k.name, k.line);
    };
    for (std::size_t i = 0; i < sys.components.size(); ++i) {
        const auto& md = s.fmus[i]->md();
        for (const auto& k : sys.components[i].connectors) {
            const ScalarVariable* v = md.find(k.name);
            if (!v)
                throw InputError(fmt::format("{}: no variable \"{}\" in {}", where_conn(s.names[i], k), k.name,
                                             s.fmus[i]->display()));
            if (k.kind == "inout")
                throw InputError(where_conn(s.names[i], k) + ": kind \"inout\" is not valid for an FMU component");
            if (k.kind != v->causality)
                throw InputError(fmt::format("{}: kind \"{}\" but variable \"{}\" has causality \"{}\"",
                                             where_conn(s.names[i], k), k.kind, v->name, v->causality));
            if (!k.type.empty() && k.type != v->type)
                throw InputError(fmt::format("{}: type {} but variable \"{}\" is {}", where_conn(s.names[i], k),
                                             k.type, v->name, v->type));
            if (!k.unit.empty() && !v->unit.empty() && k.unit != v->unit)
                throw InputError(fmt::format("{}: unit \"{}\" but variable \"{}\" has unit \"{}\" (no unit conversion)",
                                             where_conn(s.names[i], k), k.unit, v->name, v->unit));
        }
    }

    auto find_end = [&](const SspConnection& cn, const std::string& element, const std::string& connector) {
        End e;
        const std::string where = fmt::format("{}: Connection (line {})", s.file, cn.line);
        if (element.empty()) {
            e.system = true;
            for (const auto& k : sys.connectors)
                if (k.name == connector) e.conn = &k;
            if (!e.conn)
                throw InputError(fmt::format("{}: system \"{}\" has no connector \"{}\"", where, s.system_name, connector));
            e.label = s.system_name + "." + connector;
            return e;
        }
        auto it = std::find(s.names.begin(), s.names.end(), element);
        if (it == s.names.end()) throw InputError(fmt::format("{}: unknown element \"{}\"", where, element));
        e.comp = static_cast<std::size_t>(it - s.names.begin());
        for (const auto& k : sys.components[e.comp].connectors)
            if (k.name == connector) e.conn = &k;
        if (!e.conn)
            throw InputError(fmt::format("{}: component \"{}\" has no connector \"{}\"", where, element, connector));
        e.var = find_var(s.fmus[e.comp]->md(), connector);
        e.label = element + "." + connector;
        return e;
    };
    auto type_of = [&](const End& e) -> std::string {
        if (!e.system) return s.fmus[e.comp]->md().variables[*e.var].type;
        return e.conn->type;
    };
    auto unit_of = [&](const End& e) -> std::string {
        if (!e.conn->unit.empty()) return e.conn->unit;
        return e.system ? "" : s.fmus[e.comp]->md().variables[*e.var].unit;
    };

    std::map<std::string, std::string> fed;  // destination label -> where it is fed from
    // System input/parameter connectors feeding elements: values come from system-level bindings
    // or --set on "<system>.<connector>"; flattened into assignments on the element variables.
    std::multimap<std::string, VarId> system_fanout;
    for (const auto& cn : sys.connections) {
        const std::string where = fmt::format("{}: Connection (line {})", s.file, cn.line);
        End a = find_end(cn, cn.start_element, cn.start_connector);
        End b = find_end(cn, cn.end_element, cn.end_connector);
        char ao = a.system ? 'S' : 'E', bo = b.system ? 'S' : 'E';
        // start/end say nothing about direction (ssp-facts.md section 6): accept either way round.
        End *src = &a, *dst = &b;
        if (!allowed(ao, a.conn->kind, bo, b.conn->kind)) {
            if (allowed(bo, b.conn->kind, ao, a.conn->kind)) std::swap(src, dst);
            else
                throw InputError(fmt::format("{}: {} ({}) and {} ({}) cannot be connected (data flows output -> input, "
                                             "calculatedParameter -> parameter, or through system connectors)",
                                             where, a.label, a.conn->kind, b.label, b.conn->kind));
        }
        std::string ts = type_of(*src), td = type_of(*dst);
        if (!ts.empty() && !td.empty() && ts != td)
            throw InputError(fmt::format("{}: type mismatch: {} is {}, {} is {}", where, src->label, ts, dst->label, td));
        std::string us = unit_of(*src), ud = unit_of(*dst);
        if (!us.empty() && !ud.empty() && us != ud)
            throw InputError(fmt::format("{}: unit mismatch: {} is \"{}\", {} is \"{}\" (this master does not convert "
                                         "units)",
                                         where, src->label, us, dst->label, ud));
        if (cn.linear && (ts.empty() ? td : ts) != "Real")
            throw InputError(fmt::format("{}: LinearTransformation applies to Real connections only", where));
        auto [it, fresh] = fed.emplace(dst->label, where);
        if (!fresh)
            throw InputError(fmt::format("{}: {} already has an incoming connection ({})", where, dst->label, it->second));
        if (!src->system && !dst->system) {
            Link l;
            l.src = {src->comp, *src->var};
            l.dst = {dst->comp, *dst->var};
            l.factor = cn.factor;
            l.offset = cn.offset;
            l.init_only = dst->conn->kind == "parameter";
            l.where = where;
            s.links.push_back(l);
        } else if (src->system && !dst->system) {
            system_fanout.emplace(src->conn->name, VarId{dst->comp, *dst->var});
        } else if (!src->system && dst->system) {
            // A system output is just another name for the element output that feeds it.
            s.columns.push_back({s.system_name + "." + dst->conn->name, {src->comp, *src->var}});
        } else {
            throw InputError(fmt::format("{}: connections between two system connectors are not supported", where));
        }
    }

    // Element outputs first, then the system's own outputs (aliases of element outputs).
    std::vector<Column> system_columns = std::move(s.columns);
    s.columns.clear();
    record_outputs(s);
    s.columns.insert(s.columns.end(), system_columns.begin(), system_columns.end());

    // Parameter values. Component-level bindings first, then system-level ones: a higher level
    // overrides a lower one, a later binding an earlier one (ssp-facts.md section 7).
    auto apply = [&](const SspParameter& p, VarId target) {
        const ScalarVariable& v = s.var(target);
        if (p.type != (v.type == "Enumeration" ? "Integer" : v.type))
            throw InputError(fmt::format("{}: ssv:{} value for {} variable {}", p.where, p.type, v.type, s.qualified(target)));
        if (!p.unit.empty() && !v.unit.empty() && p.unit != v.unit)
            throw InputError(fmt::format("{}: unit \"{}\" but {} has unit \"{}\" (no unit conversion)", p.where, p.unit,
                                         s.qualified(target), v.unit));
        std::string why = why_not_settable(v);
        if (!why.empty()) throw InputError(fmt::format("{}: cannot set {}: {}", p.where, s.qualified(target), why));
        auto val = parse_value(v, p.value);
        if (!val) throw InputError(fmt::format("{}: \"{}\" is not a valid {} value", p.where, p.value, p.type));
        why = why_not_applicable(*val);
        if (!why.empty()) throw InputError(fmt::format("{}: {}: {}", p.where, s.qualified(target), why));
        s.assignments.push_back({target, *val, p.where});
    };
    for (std::size_t i = 0; i < sys.components.size(); ++i)
        for (const auto& p : sys.components[i].parameters) {
            auto vi = find_var(s.fmus[i]->md(), p.name);
            if (!vi) {
                std::fprintf(stderr, "rotorsim-master: warning: %s: matches no variable of %s (ignored)\n",
                             p.where.c_str(), s.names[i].c_str());
                continue;
            }
            apply(p, {i, *vi});
        }
    for (const auto& p : sys.parameters) {
        bool matched = false;
        // A system connector fed by the binding flows on to every element input it is connected to.
        auto range = system_fanout.equal_range(p.name);
        for (auto it = range.first; it != range.second; ++it) {
            apply(p, it->second);
            matched = true;
        }
        // Hierarchical names: "<child>.<variable>"; with dotted names several may match (punning).
        for (std::size_t i = 0; i < s.names.size(); ++i) {
            const std::string pre = s.names[i] + ".";
            if (p.name.compare(0, pre.size(), pre) != 0) continue;
            if (auto vi = find_var(s.fmus[i]->md(), p.name.substr(pre.size()))) {
                apply(p, {i, *vi});
                matched = true;
            }
        }
        if (!matched)
            std::fprintf(stderr, "rotorsim-master: warning: %s: matches no connector or variable of system %s (ignored)\n",
                         p.where.c_str(), s.system_name.c_str());
    }
    // Remember the fan-out so "--set <system>.<connector>=v" works as well.
    for (const auto& [name, target] : system_fanout) s.system_inputs.push_back({s.system_name + "." + name, target});
    return s;
}

void add_set_option(Scenario& s, const std::string& spec) {
    auto eq = spec.find('=');
    const std::string context = "--set " + spec;
    if (eq == std::string::npos || eq == 0)
        throw InputError(fmt::format("{}: {}: expected {}=value", s.file, context, s.is_system ? "Component.variable" : "variable"));
    const std::string name = spec.substr(0, eq), text = spec.substr(eq + 1);
    std::vector<VarId> targets;
    for (const auto& [sys_name, target] : s.system_inputs)
        if (sys_name == name) targets.push_back(target);
    if (targets.empty()) targets.push_back(resolve_name(s, name, context));
    for (const VarId& t : targets) {
        const ScalarVariable& v = s.var(t);
        std::string why = why_not_settable(v);
        if (!why.empty()) throw InputError(fmt::format("{}: {}: cannot set {}: {}", s.file, context, s.qualified(t), why));
        for (const auto& l : s.links)
            if (l.dst == t)
                throw InputError(fmt::format("{}: {}: {} is fed by a connection ({})", s.file, context, s.qualified(t), l.where));
        auto val = parse_value(v, text);
        if (!val) throw InputError(fmt::format("{}: {}: \"{}\" is not a valid {} value", s.file, context, text, v.type));
        why = why_not_applicable(*val);
        if (!why.empty()) throw InputError(fmt::format("{}: {}: {}", s.file, context, why));
        s.assignments.push_back({t, *val, context});
    }
}

void warn_unconnected_inputs(const Scenario& s, const std::vector<VarId>& fed_by_test_inputs) {
    if (!s.is_system) return;  // a single FMU's inputs are the user's to set, or to leave
    std::set<std::pair<std::size_t, std::size_t>> fed;
    for (const auto& v : fed_by_test_inputs) fed.insert({v.comp, v.var});
    for (const auto& l : s.links) fed.insert({l.dst.comp, l.dst.var});
    for (const auto& [name, target] : s.system_inputs) fed.insert({target.comp, target.var});
    for (const auto& a : s.assignments) fed.insert({a.target.comp, a.target.var});
    for (std::size_t i = 0; i < s.fmus.size(); ++i) {
        const auto& vars = s.fmus[i]->md().variables;
        for (std::size_t k = 0; k < vars.size(); ++k)
            if (vars[k].causality == "input" && !fed.count({i, k}))
                std::fprintf(stderr, "rotorsim-master: warning: %s: input %s.%s is not connected; it keeps its start "
                                     "value %s\n",
                             s.file.c_str(), s.names[i].c_str(), vars[k].name.c_str(),
                             vars[k].start.value_or("").c_str());
    }
}

}  // namespace rotorsim::master
