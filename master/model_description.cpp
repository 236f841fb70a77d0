#include "master/model_description.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_set>

#include <libxml/tree.h>

#include "master/lexical.hpp"
#include "master/xml_document.hpp"

// The checks below are the FMI 2.0 rules the XSD cannot express (fmi2-cs-facts.md section 9):
// causality/variability/initial combinations, start-value presence, unique names, and that
// ModelStructure lists exactly what the variables imply. Importers disagree on how strict to be;
// we are strict because a master that accepts an inconsistent FMU produces silently wrong runs.

namespace rotorsim::master {
namespace {

std::string str(const xmlChar* s) { return s ? reinterpret_cast<const char*>(s) : ""; }

struct Ctx {
    std::string file;  // display name
    [[noreturn]] void fail(const xmlNode* node, const std::string& element, const std::string& what) const {
        fail(node ? xmlGetLineNo(node) : -1, element, what);
    }
    // `line` < 0: no line in the message.
    [[noreturn]] void fail(long line, const std::string& element, const std::string& what) const {
        std::string where = line >= 0 ? " (line " + std::to_string(line) + ")" : "";
        throw InputError(file + ": " + element + where + ": " + what);
    }
};

std::vector<const xmlNode*> children(const xmlNode* parent, const char* name = nullptr) {
    std::vector<const xmlNode*> out;
    for (const xmlNode* c = parent ? parent->children : nullptr; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        if (name && str(c->name) != name) continue;
        out.push_back(c);
    }
    return out;
}

bool bool_attr(const Ctx& ctx, const xmlNode* n, const char* name, const std::string& element) {
    std::string v;
    if (!xml_attr(n, name, v)) return false;
    auto b = parse_xs_boolean(v);
    if (!b) ctx.fail(n, element, std::string("attribute ") + name + "=\"" + v + "\" is not a boolean");
    return *b;
}

std::optional<double> double_attr(const Ctx& ctx, const xmlNode* n, const char* name, const std::string& element) {
    std::string v;
    if (!xml_attr(n, name, v)) return std::nullopt;
    auto d = parse_xs_double(v);
    if (!d) ctx.fail(n, element, std::string("attribute ") + name + "=\"" + v + "\" is not a number");
    return d;
}

std::size_t index_attr(const Ctx& ctx, const xmlNode* n, std::size_t nvars, const std::string& element) {
    std::string v;
    if (!xml_attr(n, "index", v)) ctx.fail(n, element, "missing attribute index");
    auto i = parse_xs_unsigned(v);
    if (!i || *i < 1 || *i > nvars)
        ctx.fail(n, element, "index=\"" + v + "\" is not a ScalarVariable index (1.." + std::to_string(nvars) + ")");
    return *i;
}

struct SimpleType {
    std::string type;  // Real, Integer, ...
    std::string unit;
};

void check_start_lexical(const Ctx& ctx, const xmlNode* n, const ScalarVariable& v, const std::string& element) {
    if (!v.start) return;
    const std::string& s = *v.start;
    bool ok = true;
    if (v.type == "Real") ok = parse_xs_double(s).has_value();
    else if (v.type == "Integer" || v.type == "Enumeration") ok = parse_xs_int(s).has_value();
    else if (v.type == "Boolean") ok = parse_xs_boolean(s).has_value();
    if (!ok) ctx.fail(n, element, "start=\"" + s + "\" is not a valid " + v.type + " value");
}

// Causality x variability -> which initial column (A..E) applies, or 0 for illegal.
char combination(const std::string& causality, const std::string& variability) {
    if (variability == "constant") return (causality == "output" || causality == "local") ? 'A' : 0;
    if (variability == "fixed" || variability == "tunable") {
        if (causality == "parameter") return 'A';
        if (causality == "calculatedParameter" || causality == "local") return 'B';
        return 0;
    }
    if (variability == "discrete" || variability == "continuous") {
        if (causality == "input") return 'D';
        if (causality == "output" || causality == "local") return 'C';
        if (causality == "independent") return variability == "continuous" ? 'E' : 0;
        return 0;
    }
    return 0;
}

void check_variable_rules(const Ctx& ctx, const xmlNode* n, ScalarVariable& v, const std::string& element,
                          bool has_initial) {
    static const std::set<std::string> causalities{"parameter", "calculatedParameter", "input", "output", "local",
                                                   "independent"};
    static const std::set<std::string> variabilities{"constant", "fixed", "tunable", "discrete", "continuous"};
    if (!causalities.count(v.causality)) ctx.fail(n, element, "unknown causality \"" + v.causality + "\"");
    if (!variabilities.count(v.variability)) ctx.fail(n, element, "unknown variability \"" + v.variability + "\"");
    if (v.type != "Real" && v.variability == "continuous")
        ctx.fail(n, element, v.type + " variable cannot have variability \"continuous\" (the default); only Real can");
    char col = combination(v.causality, v.variability);
    if (!col)
        ctx.fail(n, element,
                 "causality \"" + v.causality + "\" with variability \"" + v.variability + "\" is not allowed");
    if (has_initial) {
        static const std::set<std::string> initials{"exact", "approx", "calculated"};
        if (!initials.count(v.initial)) ctx.fail(n, element, "unknown initial \"" + v.initial + "\"");
    }
    switch (col) {
    case 'A':
        if (!has_initial) v.initial = "exact";
        else if (v.initial != "exact")
            ctx.fail(n, element, "initial=\"" + v.initial + "\" not allowed with causality \"" + v.causality +
                                     "\" and variability \"" + v.variability + "\" (only exact)");
        break;
    case 'B':
        if (!has_initial) v.initial = "calculated";
        else if (v.initial == "exact")
            ctx.fail(n, element, "initial=\"exact\" not allowed with causality \"" + v.causality +
                                     "\" and variability \"" + v.variability + "\" (approx or calculated)");
        break;
    case 'C':
        if (!has_initial) v.initial = "calculated";
        break;
    default:  // D, E: inputs and the independent variable have no initial
        if (has_initial)
            ctx.fail(n, element, "initial not allowed with causality \"" + v.causality + "\"");
        v.initial.clear();
        break;
    }
    if (v.causality == "input" && !v.start) ctx.fail(n, element, "input requires a start value");
    if ((v.initial == "exact" || v.initial == "approx") && !v.start)
        ctx.fail(n, element, "initial=\"" + v.initial + "\" requires a start value");
    if (v.initial == "calculated" && v.start)
        ctx.fail(n, element, "start value not allowed with initial=\"calculated\"");
    if (v.causality == "independent") {
        if (v.type != "Real") ctx.fail(n, element, "the independent variable must be Real");
        if (v.start) ctx.fail(n, element, "the independent variable must not have a start value");
    }
}

std::vector<std::size_t> parse_index_list(const Ctx& ctx, const xmlNode* n, const std::string& text,
                                          std::size_t nvars, const std::string& element, const char* attr) {
    std::vector<std::size_t> out;
    std::istringstream is(text);
    std::string tok;
    while (is >> tok) {
        auto i = parse_xs_unsigned(tok);
        if (!i || *i < 1 || *i > nvars)
            ctx.fail(n, element, std::string(attr) + " item \"" + tok + "\" is not a ScalarVariable index");
        if (!out.empty() && *i <= out.back())
            ctx.fail(n, element, std::string(attr) + " must be strictly ascending");
        out.push_back(*i);
    }
    return out;
}

}  // namespace

const ScalarVariable* ModelDescription::find(const std::string& name) const {
    for (const auto& v : variables)
        if (v.name == name) return &v;
    return nullptr;
}

namespace {

// Walks the document in order with XmlStream, expanding one small element at a time (a
// ScalarVariable, a UnitDefinitions, ...), never the whole ModelVariables or ModelStructure. The
// checks and their order are those of the former DOM walk; the schema fixes the element order
// (ModelVariables before ModelStructure, Outputs before Derivatives before InitialUnknowns), so
// document order is the order the checks need.
struct Parser {
    Parser(const Ctx& c, XmlStream& x, ModelDescription& m) : ctx(c), xs(x), md(m) {}
    const Ctx& ctx;
    XmlStream& xs;
    ModelDescription& md;
    long root_line = -1;
    std::set<std::string> units;
    std::map<std::string, SimpleType> types;
    // Variable names seen so far, as indices into md.variables (a set of strings would hold a
    // second copy of every name: ~100 bytes per variable).
    struct NameHash {
        using is_transparent = void;
        const std::vector<ScalarVariable>* vars;
        std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
        std::size_t operator()(std::uint32_t i) const { return (*this)((*vars)[i].name); }
    };
    struct NameEq {
        using is_transparent = void;
        const std::vector<ScalarVariable>* vars;
        std::string_view name(std::string_view s) const { return s; }
        std::string_view name(std::uint32_t i) const { return (*vars)[i].name; }
        template <class A, class B> bool operator()(const A& a, const B& b) const { return name(a) == name(b); }
    };
    std::unordered_set<std::uint32_t, NameHash, NameEq> names{0, NameHash{&md.variables}, NameEq{&md.variables}};
    bool seen_independent = false;
    bool capabilities_checked = false;
    bool seen_cs = false, seen_ud = false, seen_td = false, seen_lc = false, seen_de = false, seen_mv = false,
         seen_ms = false;

    void run();
    void co_simulation(const xmlNode* cs);
    void check_capabilities();
    void unit_definitions(const xmlNode* ud);
    void type_definitions(const xmlNode* td);
    void scalar_variable(const xmlNode* sv);
    void variables_done();
    void model_structure();
    // Calls f(node) for each <Unknown> child of the current element (attributes only).
    template <class F> void for_each_unknown(F f) {
        const int d = xs.depth();
        for (bool more = xs.first_child(); more; more = xs.next_sibling(d))
            if (str(xs.node()->name) == "Unknown") f(xs.node());
    }
};

void Parser::run() {
    while (xs.read() && !xs.at_element()) {
    }
    const xmlNode* root = xs.at_element() ? xs.node() : nullptr;
    if (!root) throw InputError(ctx.file + ": no root element");
    root_line = xmlGetLineNo(root);
    // FMI 2.0 modelDescription has no namespace; a namespaced root is some other kind of file.
    if (!xml_is(root, "fmiModelDescription"))
        ctx.fail(root, "<" + str(root->name) + ">", "root element must be <fmiModelDescription> (no namespace)");

    md.fmi_version = xml_attr_or(root, "fmiVersion", "");
    if (md.fmi_version != "2.0")
        ctx.fail(root, "fmiModelDescription",
                 "fmiVersion=\"" + md.fmi_version + "\" is not supported (must be exactly \"2.0\")");
    if (!xml_attr(root, "modelName", md.model_name)) ctx.fail(root, "fmiModelDescription", "missing modelName");
    if (!xml_attr(root, "guid", md.guid) || md.guid.empty())
        ctx.fail(root, "fmiModelDescription", "missing guid");

    // As with the DOM's first-child lookup, a repeated section (schema-invalid) is ignored.
    const int d = xs.depth();
    for (bool more = xs.first_child(); more; more = xs.next_sibling(d)) {
        const std::string name = str(xs.node()->name);
        if (name == "ModelExchange") {
            md.has_model_exchange = true;
            continue;
        }
        if (name == "CoSimulation") {
            if (!seen_cs) co_simulation(xs.node());
            seen_cs = true;
            continue;
        }
        check_capabilities();
        if (name == "UnitDefinitions" && !seen_ud) {
            seen_ud = true;
            unit_definitions(xs.expand());
        } else if (name == "TypeDefinitions" && !seen_td) {
            seen_td = true;
            type_definitions(xs.expand());
        } else if (name == "LogCategories" && !seen_lc) {
            seen_lc = true;
            for (const xmlNode* c : children(xs.expand(), "Category"))
                md.log_categories.push_back(xml_attr_or(c, "name", ""));
        } else if (name == "DefaultExperiment" && !seen_de) {
            seen_de = true;
            const xmlNode* de = xs.node();
            md.default_experiment.start_time = double_attr(ctx, de, "startTime", "DefaultExperiment");
            md.default_experiment.stop_time = double_attr(ctx, de, "stopTime", "DefaultExperiment");
            md.default_experiment.tolerance = double_attr(ctx, de, "tolerance", "DefaultExperiment");
            md.default_experiment.step_size = double_attr(ctx, de, "stepSize", "DefaultExperiment");
        } else if (name == "ModelVariables" && !seen_mv) {
            seen_mv = true;
            // Exact for any real file (an upper bound: the tag may also occur in comments), so the
            // vector neither grows by doubling (2x the structs at the last copy) nor ends half empty.
            md.variables.reserve(xs.tag_count());
            names.reserve(xs.tag_count());
            const int dv = xs.depth();
            for (bool v = xs.first_child(); v; v = xs.next_sibling(dv))
                if (str(xs.node()->name) == "ScalarVariable") scalar_variable(xs.expand());
            variables_done();
        } else if (name == "ModelStructure" && !seen_ms) {
            if (!seen_mv) ctx.fail(root_line, "fmiModelDescription", "missing <ModelVariables>");
            seen_ms = true;
            model_structure();
        }
    }
    check_capabilities();
    if (!seen_mv) ctx.fail(root_line, "fmiModelDescription", "missing <ModelVariables>");
    if (!seen_ms) ctx.fail(root_line, "fmiModelDescription", "missing <ModelStructure>");
}

void Parser::co_simulation(const xmlNode* cs) {
    CoSimulationCapabilities c;
    if (!xml_attr(cs, "modelIdentifier", c.model_identifier) || c.model_identifier.empty())
        ctx.fail(cs, "CoSimulation", "missing modelIdentifier");
    // modelIdentifier becomes a file name: refuse anything that could escape binaries/linux64.
    for (char ch : c.model_identifier)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'))
            ctx.fail(cs, "CoSimulation", "modelIdentifier=\"" + c.model_identifier + "\" is not a C identifier");
    c.can_handle_variable_step = bool_attr(ctx, cs, "canHandleVariableCommunicationStepSize", "CoSimulation");
    c.can_get_and_set_state = bool_attr(ctx, cs, "canGetAndSetFMUstate", "CoSimulation");
    c.can_serialize_state = bool_attr(ctx, cs, "canSerializeFMUstate", "CoSimulation");
    c.needs_execution_tool = bool_attr(ctx, cs, "needsExecutionTool", "CoSimulation");
    c.can_be_instantiated_only_once = bool_attr(ctx, cs, "canBeInstantiatedOnlyOncePerProcess", "CoSimulation");
    md.co_simulation = c;
}

// ModelExchange and CoSimulation come first; checked once the first later element (or the end) is seen.
void Parser::check_capabilities() {
    if (capabilities_checked) return;
    capabilities_checked = true;
    if (!md.co_simulation && !md.has_model_exchange)
        ctx.fail(root_line, "fmiModelDescription", "neither <CoSimulation> nor <ModelExchange> present");
}

void Parser::unit_definitions(const xmlNode* ud) {
    for (const xmlNode* u : children(ud, "Unit")) units.insert(xml_attr_or(u, "name", ""));
}

void Parser::type_definitions(const xmlNode* td) {
    for (const xmlNode* st : children(td, "SimpleType")) {
        std::string name = xml_attr_or(st, "name", "");
        auto kids = children(st);
        if (kids.size() != 1) ctx.fail(st, "SimpleType \"" + name + "\"", "must have exactly one type element");
        SimpleType t{str(kids[0]->name), xml_attr_or(kids[0], "unit", "")};
        if (!t.unit.empty() && !units.count(t.unit))
            ctx.fail(st, "SimpleType \"" + name + "\"", "unit \"" + t.unit + "\" is not defined in UnitDefinitions");
        if (!types.emplace(name, t).second) ctx.fail(st, "SimpleType \"" + name + "\"", "duplicate type name");
    }
}

void Parser::scalar_variable(const xmlNode* sv) {
    ScalarVariable v;
    v.line = static_cast<int>(xmlGetLineNo(sv));
    if (!xml_attr(sv, "name", v.name) || v.name.empty()) ctx.fail(sv, "ScalarVariable", "missing name");
    const std::string element = "ScalarVariable \"" + v.name + "\"";
    if (names.find(std::string_view(v.name)) != names.end()) ctx.fail(sv, element, "duplicate variable name");
    std::string vr;
    if (!xml_attr(sv, "valueReference", vr)) ctx.fail(sv, element, "missing valueReference");
    auto vr_num = parse_xs_unsigned(vr);
    if (!vr_num || *vr_num > 0xFFFFFFFFul) ctx.fail(sv, element, "valueReference=\"" + vr + "\" is not an unsigned int");
    v.value_reference = static_cast<std::uint32_t>(*vr_num);
    v.description = xml_attr_or(sv, "description", "");
    v.causality = xml_attr_or(sv, "causality", "local");
    v.variability = xml_attr_or(sv, "variability", "continuous");
    bool has_initial = xml_attr(sv, "initial", v.initial);
    auto kids = children(sv);
    const xmlNode* te = nullptr;
    for (const xmlNode* k : kids) {
        std::string kn = str(k->name);
        if (kn == "Real" || kn == "Integer" || kn == "Boolean" || kn == "String" || kn == "Enumeration") {
            if (te) ctx.fail(sv, element, "more than one type element");
            te = k;
        }
    }
    if (!te) ctx.fail(sv, element, "missing type element (Real, Integer, Boolean, String or Enumeration)");
    v.type = str(te->name);
    std::string start;
    if (xml_attr(te, "start", start)) v.start = start;
    v.declared_type = xml_attr_or(te, "declaredType", "");
    if (!v.declared_type.empty()) {
        auto it = types.find(v.declared_type);
        if (it == types.end())
            ctx.fail(sv, element, "declaredType \"" + v.declared_type + "\" is not defined in TypeDefinitions");
        if (it->second.type != v.type)
            ctx.fail(sv, element, "declaredType \"" + v.declared_type + "\" is a " + it->second.type +
                                      " type, the variable is " + v.type);
        if (v.type == "Real") v.unit = it->second.unit;  // the variable's own unit overrides below
    } else if (v.type == "Enumeration") {
        ctx.fail(sv, element, "Enumeration variable requires declaredType");
    }
    if (v.type == "Real") {
        std::string u;
        if (xml_attr(te, "unit", u)) v.unit = u;
        v.display_unit = xml_attr_or(te, "displayUnit", "");
        if (!v.unit.empty() && !units.count(v.unit))
            ctx.fail(sv, element, "unit \"" + v.unit + "\" is not defined in UnitDefinitions");
        std::string d;
        if (xml_attr(te, "derivative", d)) {
            auto di = parse_xs_unsigned(d);
            if (!di || *di < 1) ctx.fail(sv, element, "derivative=\"" + d + "\" is not a ScalarVariable index");
            v.derivative = *di;
        }
    }
    check_start_lexical(ctx, te, v, element);
    check_variable_rules(ctx, sv, v, element, has_initial);
    if (v.causality == "independent") {
        if (seen_independent) ctx.fail(sv, element, "more than one variable with causality \"independent\"");
        seen_independent = true;
    }
    md.variables.push_back(std::move(v));
    names.insert(static_cast<std::uint32_t>(md.variables.size() - 1));
}

void Parser::variables_done() {
    const std::size_t n = md.variables.size();
    for (std::size_t i = 0; i < n; ++i) {
        const auto& v = md.variables[i];
        if (v.derivative && (*v.derivative > n || md.variables[*v.derivative - 1].type != "Real"))
            ctx.fail(v.line, "ScalarVariable \"" + v.name + "\"",
                     "derivative=\"" + std::to_string(*v.derivative) + "\" does not name a Real variable");
    }
}

void Parser::model_structure() {
    const std::size_t n = md.variables.size();
    const long ms_line = xmlGetLineNo(xs.node());
    const int d = xs.depth();
    bool seen_outs = false, seen_ders = false, seen_iu = false, outputs_checked = false;
    long outs_line = -1, iu_line = -1;
    std::set<std::size_t> listed, expected;

    // Outputs: exactly one Unknown per causality="output" variable (FMPy and fmusim insist).
    auto check_outputs = [&] {
        if (outputs_checked) return;
        outputs_checked = true;
        for (std::size_t i = 0; i < n; ++i)
            if (md.variables[i].causality == "output" && !listed.count(i + 1))
                ctx.fail(seen_outs ? outs_line : ms_line, "ModelStructure/Outputs",
                         "output \"" + md.variables[i].name + "\" (index " + std::to_string(i + 1) + ") is not listed");
    };
    // InitialUnknowns: exactly {outputs approx|calculated} + {calculatedParameters} + {listed
    // derivatives and their states with approx|calculated}, sorted, no duplicates.
    auto expect_initial_unknowns = [&] {
        auto not_exact = [&](std::size_t idx) {
            const auto& in = md.variables[idx - 1].initial;
            return in == "approx" || in == "calculated";
        };
        for (std::size_t i = 1; i <= n; ++i) {
            const auto& v = md.variables[i - 1];
            if ((v.causality == "output" && not_exact(i)) || v.causality == "calculatedParameter") expected.insert(i);
        }
        for (std::size_t der : md.derivatives) {
            if (not_exact(der)) expected.insert(der);
            std::size_t st = *md.variables[der - 1].derivative;
            if (not_exact(st)) expected.insert(st);
        }
    };

    for (bool more = xs.first_child(); more; more = xs.next_sibling(d)) {
        const std::string name = str(xs.node()->name);
        if (name == "Outputs" && !seen_outs) {
            seen_outs = true;
            outs_line = xmlGetLineNo(xs.node());
            for_each_unknown([&](const xmlNode* u) {
                const std::string element = "ModelStructure/Outputs/Unknown";
                std::size_t idx = index_attr(ctx, u, n, element);
                const auto& v = md.variables[idx - 1];
                if (v.causality != "output")
                    ctx.fail(u, element, "index " + std::to_string(idx) + " (\"" + v.name + "\") has causality \"" +
                                             v.causality + "\", not output");
                if (!listed.insert(idx).second) ctx.fail(u, element, "output \"" + v.name + "\" listed twice");
                OutputDependency od;
                od.index = idx;
                std::string deps;
                if (xml_attr(u, "dependencies", deps))
                    od.dependencies = parse_index_list(ctx, u, deps, n, element, "dependencies");
                std::string kinds;
                if (xml_attr(u, "dependenciesKind", kinds)) {
                    if (!od.dependencies) ctx.fail(u, element, "dependenciesKind without dependencies");
                    std::istringstream is(kinds);
                    std::size_t count = 0;
                    std::string tok;
                    while (is >> tok) ++count;
                    if (count != od.dependencies->size())
                        ctx.fail(u, element, "dependenciesKind has " + std::to_string(count) +
                                                 " items, dependencies has " + std::to_string(od.dependencies->size()));
                }
                md.outputs.push_back(std::move(od));
            });
        } else if (name == "Derivatives" && !seen_ders) {
            check_outputs();
            seen_ders = true;
            for_each_unknown([&](const xmlNode* u) {
                const std::string element = "ModelStructure/Derivatives/Unknown";
                std::size_t idx = index_attr(ctx, u, n, element);
                if (!md.variables[idx - 1].derivative)
                    ctx.fail(u, element, "\"" + md.variables[idx - 1].name + "\" has no derivative attribute");
                md.derivatives.push_back(idx);
            });
        } else if (name == "InitialUnknowns" && !seen_iu) {
            check_outputs();
            seen_iu = true;
            iu_line = xmlGetLineNo(xs.node());
            expect_initial_unknowns();
            for_each_unknown([&](const xmlNode* u) {
                const std::string element = "ModelStructure/InitialUnknowns/Unknown";
                std::size_t idx = index_attr(ctx, u, n, element);
                if (!md.initial_unknowns.empty() && idx <= md.initial_unknowns.back())
                    ctx.fail(u, element, "indices must be sorted and unique (index " + std::to_string(idx) + ")");
                if (!expected.count(idx))
                    ctx.fail(u, element, "\"" + md.variables[idx - 1].name + "\" (index " + std::to_string(idx) +
                                             ") is not an initial unknown (causality \"" +
                                             md.variables[idx - 1].causality + "\", initial \"" +
                                             md.variables[idx - 1].initial + "\")");
                std::string deps;
                if (xml_attr(u, "dependencies", deps)) parse_index_list(ctx, u, deps, n, element, "dependencies");
                md.initial_unknowns.push_back(idx);
            });
        }
    }
    check_outputs();
    if (!seen_iu) expect_initial_unknowns();
    // initial_unknowns is strictly ascending (checked above): binary search, not a linear scan per index.
    for (std::size_t idx : expected)
        if (!std::binary_search(md.initial_unknowns.begin(), md.initial_unknowns.end(), idx))
            ctx.fail(seen_iu ? iu_line : ms_line, "ModelStructure/InitialUnknowns",
                     "\"" + md.variables[idx - 1].name + "\" (index " + std::to_string(idx) + ") must be listed");
}

}  // namespace

ModelDescription parse_model_description(const std::string& xml_path, const std::string& xsd_path,
                                         const std::string& display_name) {
    Ctx ctx{display_name.empty() ? xml_path : display_name};
    XmlStream xs(xml_path, xsd_path, ctx.file, "<ScalarVariable");
    ModelDescription md;
    try {
        Parser(ctx, xs, md).run();
        xs.finish();
    } catch (const InputError&) {
        // Malformed XML or a schema violation anywhere outranks an FMI rule broken earlier in the
        // file, as when the whole document was parsed and validated before these checks.
        xs.finish();
        throw;
    }
    return md;
}

}  // namespace rotorsim::master
