#include "master/record_patterns.hpp"

#include <set>
#include <utility>

#include <fnmatch.h>

#include <fmt/format.h>

namespace rotorsim::master {
namespace {

bool has_glob(const std::string& p) { return p.find_first_of("*?[\\") != std::string::npos; }

struct Pattern {
    std::string text, option;  // option: "--record" or "--record-only", for messages
    bool exact_hit = false;    // some column name equals the text
    bool glob_hit = false;
};

}  // namespace

void select_columns(Scenario& s, const std::vector<std::string>& record, const std::vector<std::string>& record_only) {
    if (record.empty() && record_only.empty()) return;  // the default columns; nothing to scan
    std::vector<Pattern> patterns;
    for (const auto& p : record) patterns.push_back({p, "--record"});
    for (const auto& p : record_only) patterns.push_back({p, "--record-only"});

    // Exact names win over globs: first find every pattern that is literally a column name, so
    // "a.x[1]" means that variable and not "a.x1".
    auto exact_pass = [&](const std::string& name) {
        for (auto& p : patterns)
            if (p.text == name) p.exact_hit = true;
    };
    auto matches = [&](const std::string& name) {
        bool any = false;
        for (auto& p : patterns) {
            if (p.text == name) any = true;
            else if (!p.exact_hit && has_glob(p.text) && fnmatch(p.text.c_str(), name.c_str(), 0) == 0) {
                p.glob_hit = true;
                any = true;
            }
        }
        return any;
    };

    // The default columns and which variables they already show under their own name.
    std::set<std::pair<std::size_t, std::size_t>> shown;
    for (const auto& c : s.columns) {
        exact_pass(c.name);
        if (c.name == s.qualified(c.var)) shown.insert({c.var.comp, c.var.var});
    }
    std::string name;  // built once per variable and reused: no copy of every name is kept
    auto qualified = [&](std::size_t comp, const ScalarVariable& v) -> const std::string& {
        name.clear();
        if (s.is_system) name = s.names[comp] + ".";
        name += v.name;
        return name;
    };
    for (std::size_t c = 0; c < s.fmus.size(); ++c)
        for (const auto& v : s.fmus[c]->md().variables) exact_pass(qualified(c, v));

    std::vector<Column> columns;
    const bool only = !record_only.empty();
    for (const auto& c : s.columns)
        if (matches(c.name) || !only) columns.push_back(c);
    for (std::size_t c = 0; c < s.fmus.size(); ++c) {
        const auto& vars = s.fmus[c]->md().variables;
        for (std::size_t i = 0; i < vars.size(); ++i) {
            if (shown.count({c, i})) continue;
            if (matches(qualified(c, vars[i]))) columns.push_back({name, VarId{c, i}});
        }
    }
    for (const auto& p : patterns) {
        if (p.exact_hit || p.glob_hit) continue;
        const std::string context = p.option + " " + p.text;
        // An exact name: the resolver's words say why it names nothing (no such component, ...).
        if (!has_glob(p.text)) resolve_variable(s, p.text, s.file + ": " + context);
        throw InputError(fmt::format("{}: {}: matches no variable", s.file, context));
    }
    s.columns = std::move(columns);
}

}  // namespace rotorsim::master
