#include "master/stepping/loop_group.hpp"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

namespace rotorsim::master::stepping {

std::vector<LoopGroup> find_loop_groups(const Scenario& s, const SystemGraph& graph, const std::vector<Comp>& comps) {
    const std::size_t nc = comps.size();
    // Union-find over components: loops sharing a component are one group.
    std::vector<std::size_t> parent(nc);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](std::size_t c) {
        while (parent[c] != c) c = parent[c] = parent[parent[c]];
        return c;
    };
    std::vector<bool> on_loop(nc, false);
    for (const auto& lc : graph.loop_components)
        for (std::size_t c : lc) {
            on_loop[c] = true;
            parent[root(c)] = root(lc.front());
        }
    std::vector<LoopGroup> groups;
    std::vector<int> group_of(nc, -1);
    for (std::size_t c : graph.order) {
        if (!on_loop[c]) continue;
        std::size_t r = root(c);
        if (group_of[r] < 0) {
            group_of[r] = static_cast<int>(groups.size());
            groups.emplace_back();
        }
        group_of[c] = group_of[r];
        groups[static_cast<std::size_t>(group_of[r])].members.push_back(c);
    }
    for (std::size_t l = 0; l < graph.loops.size(); ++l) {
        const auto& path = graph.loops[l];
        std::string text;
        for (const auto& v : path) text += v + " -> ";
        groups[static_cast<std::size_t>(group_of[graph.loop_components[l].front()])].loops.push_back(text + path.front());
    }
    // The transfers were built link by link (cosim.cpp): count them the same way.
    std::vector<std::size_t> n_init(nc, 0), n_step(nc, 0);
    for (const auto& l : s.links) {
        const std::size_t d = l.dst.comp;
        const std::size_t init_index = n_init[d]++;
        const std::size_t step_index = l.init_only ? 0 : n_step[d]++;
        if (group_of[d] < 0 || group_of[d] != group_of[l.src.comp]) continue;
        if (kind_of(s.var(l.dst).type) != kReal) continue;  // Integer/Boolean/String: transferred, not iterated
        LoopGroup& g = groups[static_cast<std::size_t>(group_of[d])];
        g.init_unknowns.push_back({d, init_index, s.qualified(l.dst)});
        if (!l.init_only) g.step_unknowns.push_back({d, step_index, s.qualified(l.dst)});
    }
    for (auto& g : groups) {
        for (std::size_t m : g.members) {
            const auto& cs = s.fmus[m]->md().co_simulation;
            if (!cs || !cs->can_get_and_set_state) g.no_state.push_back(s.names[m]);
        }
        g.iterate_steps = g.no_state.empty() && !g.step_unknowns.empty();
        g.saved.assign(g.members.size(), nullptr);
    }
    return groups;
}

namespace {

std::vector<std::string> names_of(const std::vector<LoopUnknown>& unknowns) {
    std::vector<std::string> v;
    for (const auto& u : unknowns) v.push_back(u.name);
    return v;
}

}  // namespace

void solve_group_at_init(LoopGroup& g, std::vector<Comp>& comps, const LoopOptions& opt, const Watcher& watched,
                         const std::string& where, double t0) {
    if (g.init_unknowns.empty()) return;
    std::vector<double> u;
    for (const auto& k : g.init_unknowns) {
        const Comp& c = comps[k.comp];
        u.push_back(c.init_writes.r[c.init_in[k.transfer].dst.pos]);
    }
    LoopEvaluation eval = [&](const std::vector<double>& x, std::vector<double>& out) {
        for (std::size_t m : g.members) {
            Comp& c = comps[m];
            auto w = watched(m, "algebraic loop at initialization (fmi2Set*/fmi2Get*)", t0);
            transfer(comps, c.init_writes, c.init_in);
            for (std::size_t k = 0; k < g.init_unknowns.size(); ++k)
                if (g.init_unknowns[k].comp == m)
                    c.init_writes.r[c.init_in[g.init_unknowns[k].transfer].dst.pos] = x[k];
            set_all(*c.inst, c.init_writes);
            get_all(c, true);
        }
        for (std::size_t k = 0; k < g.init_unknowns.size(); ++k)
            out[k] = transferred_real(comps, comps[g.init_unknowns[k].comp].init_in[g.init_unknowns[k].transfer]);
    };
    LoopSolveStats st = solve_loop(u, eval, opt, where, names_of(g.init_unknowns), t0, &g.init_jacobian);
    g.evaluations += static_cast<std::size_t>(st.evaluations);
    g.most_iterations = std::max(g.most_iterations, st.iterations);
}

void solve_group_step(LoopGroup& g, std::vector<Comp>& comps, const LoopOptions& opt, const Watcher& watched,
                      const std::string& where, double t, double h, const std::function<bool(std::size_t)>& step) {
    for (std::size_t j = 0; j < g.members.size(); ++j) {
        auto w = watched(g.members[j], "fmi2GetFMUstate", t);
        comps[g.members[j]].inst->get_state(&g.saved[j]);
    }
    // Start from what the connections deliver at t (the one-step-delay value).
    std::vector<double> u;
    for (const auto& k : g.step_unknowns) u.push_back(transferred_real(comps, comps[k.comp].step_in[k.transfer]));
    bool first = true;
    LoopEvaluation eval = [&](const std::vector<double>& x, std::vector<double>& out) {
        for (std::size_t j = 0; j < g.members.size(); ++j) {
            const std::size_t m = g.members[j];
            Comp& c = comps[m];
            if (!first) {
                auto w = watched(m, "fmi2SetFMUstate", t);
                c.inst->set_state(g.saved[j]);
            }
            {
                auto w = watched(m, "fmi2Set* (inputs)", t);
                transfer(comps, c.writes, c.step_in);
                for (std::size_t k = 0; k < g.step_unknowns.size(); ++k)
                    if (g.step_unknowns[k].comp == m) c.writes.r[c.step_in[g.step_unknowns[k].transfer].dst.pos] = x[k];
                set_all(*c.inst, c.writes);
            }
            if (!step(m))
                throw SimulationError(fmt::format("{}: instance \"{}\" ended the simulation at t={} inside an iterated "
                                                  "algebraic loop (use --loops delay)",
                                                  where, c.inst->name(), c.inst->last_successful_time()));
            auto w = watched(m, "fmi2Get* (outputs)", t + h);
            get_all(c, false);
        }
        first = false;
        for (std::size_t k = 0; k < g.step_unknowns.size(); ++k)
            out[k] = transferred_real(comps, comps[g.step_unknowns[k].comp].step_in[g.step_unknowns[k].transfer]);
    };
    LoopSolveStats st = solve_loop(u, eval, opt, where, names_of(g.step_unknowns), t + h, &g.step_jacobian);
    ++g.solves;
    g.evaluations += static_cast<std::size_t>(st.evaluations);
    g.most_iterations = std::max(g.most_iterations, st.iterations);
}

}  // namespace rotorsim::master::stepping
