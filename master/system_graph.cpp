#include "master/system_graph.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <queue>

namespace rotorsim::master {
namespace {

// Tarjan's strongly connected components; returns the component id of every node.
std::vector<int> scc(const std::vector<std::vector<std::size_t>>& adj, int& count) {
    const std::size_t n = adj.size();
    std::vector<int> index(n, -1), low(n, 0), comp(n, -1);
    std::vector<bool> on(n, false);
    std::vector<std::size_t> stack;
    int next = 0;
    count = 0;
    // Iterative, so a large system cannot overflow the call stack.
    for (std::size_t root = 0; root < n; ++root) {
        if (index[root] >= 0) continue;
        std::vector<std::pair<std::size_t, std::size_t>> work{{root, 0}};
        while (!work.empty()) {
            auto& [v, i] = work.back();
            if (i == 0 && index[v] < 0) {
                index[v] = low[v] = next++;
                stack.push_back(v);
                on[v] = true;
            }
            if (i < adj[v].size()) {
                std::size_t w = adj[v][i++];
                if (index[w] < 0) {
                    work.push_back({w, 0});
                } else if (on[w]) {
                    low[v] = std::min(low[v], index[w]);
                }
                continue;
            }
            if (low[v] == index[v]) {
                for (;;) {
                    std::size_t w = stack.back();
                    stack.pop_back();
                    on[w] = false;
                    comp[w] = count;
                    if (w == v) break;
                }
                ++count;
            }
            std::size_t done = v;
            work.pop_back();
            if (!work.empty()) low[work.back().first] = std::min(low[work.back().first], low[done]);
        }
    }
    return comp;
}

}  // namespace

SystemGraph analyse_system(const std::vector<const ModelDescription*>& mds, const std::vector<std::string>& names,
                           const std::vector<Link>& links) {
    SystemGraph g;
    const std::size_t nc = mds.size();

    // Variable graph: node per (component, variable).
    std::vector<std::size_t> base(nc + 1, 0);
    for (std::size_t c = 0; c < nc; ++c) base[c + 1] = base[c] + mds[c]->variables.size();
    std::vector<std::vector<std::size_t>> adj(base[nc]);
    for (const auto& l : links)
        if (!l.init_only) adj[base[l.src.comp] + l.src.var].push_back(base[l.dst.comp] + l.dst.var);
    for (std::size_t c = 0; c < nc; ++c) {
        const auto& md = *mds[c];
        for (const auto& od : md.outputs) {
            std::size_t out = base[c] + od.index - 1;
            if (od.dependencies) {
                for (std::size_t d : *od.dependencies)
                    if (md.variables[d - 1].causality == "input") adj[base[c] + d - 1].push_back(out);
            } else {
                for (std::size_t i = 0; i < md.variables.size(); ++i)
                    if (md.variables[i].causality == "input") adj[base[c] + i].push_back(out);
            }
        }
    }
    int nscc = 0;
    std::vector<int> vcomp = scc(adj, nscc);
    // Only components of two or more nodes are loops; most variables are a component of their own
    // (collecting those cost ~64 bytes per variable of a 400,000-variable FMU).
    std::vector<std::size_t> scc_size(static_cast<std::size_t>(nscc), 0);
    for (int c : vcomp) ++scc_size[static_cast<std::size_t>(c)];
    std::map<int, std::vector<std::size_t>> members;
    for (std::size_t v = 0; v < vcomp.size(); ++v)
        if (scc_size[static_cast<std::size_t>(vcomp[v])] >= 2) members[vcomp[v]].push_back(v);
    auto label = [&](std::size_t node) {
        std::size_t c = static_cast<std::size_t>(std::upper_bound(base.begin(), base.end(), node) - base.begin()) - 1;
        return names[c] + "." + mds[c]->variables[node - base[c]].name;
    };
    for (auto& [id, nodes] : members) {
        if (nodes.size() < 2) continue;
        // Report the loop in flow order starting from its first node, for a readable message.
        std::vector<std::string> path;
        std::vector<bool> seen(adj.size(), false);
        std::size_t v = nodes.front();
        while (!seen[v]) {
            seen[v] = true;
            path.push_back(label(v));
            std::size_t nextv = v;
            for (std::size_t w : adj[v])
                if (vcomp[w] == id) {
                    nextv = w;
                    break;
                }
            if (nextv == v) break;
            v = nextv;
        }
        g.loops.push_back(path);
        std::vector<std::size_t> comps;
        for (std::size_t node : nodes)
            comps.push_back(static_cast<std::size_t>(std::upper_bound(base.begin(), base.end(), node) - base.begin()) - 1);
        std::sort(comps.begin(), comps.end());
        comps.erase(std::unique(comps.begin(), comps.end()), comps.end());
        g.loop_components.push_back(comps);
    }

    // Component order: condensation of the component graph, Kahn's algorithm preferring the
    // lowest declaration index so unrelated components keep the order the user wrote.
    std::vector<std::vector<std::size_t>> cadj(nc);
    for (const auto& l : links)
        if (!l.init_only && l.src.comp != l.dst.comp) cadj[l.src.comp].push_back(l.dst.comp);
    int ncs = 0;
    std::vector<int> ccomp = scc(cadj, ncs);
    std::vector<std::vector<std::size_t>> in_scc(static_cast<std::size_t>(ncs));
    for (std::size_t c = 0; c < nc; ++c) in_scc[static_cast<std::size_t>(ccomp[c])].push_back(c);
    std::vector<std::vector<int>> dag(static_cast<std::size_t>(ncs));
    std::vector<int> indeg(static_cast<std::size_t>(ncs), 0);
    for (std::size_t c = 0; c < nc; ++c)
        for (std::size_t d : cadj[c])
            if (ccomp[c] != ccomp[d]) {
                dag[static_cast<std::size_t>(ccomp[c])].push_back(ccomp[d]);
                ++indeg[static_cast<std::size_t>(ccomp[d])];
            }
    using Item = std::pair<std::size_t, int>;  // (lowest member index, scc id)
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> ready;
    for (int s = 0; s < ncs; ++s)
        if (indeg[static_cast<std::size_t>(s)] == 0) ready.push({in_scc[static_cast<std::size_t>(s)].front(), s});
    while (!ready.empty()) {
        int s = ready.top().second;
        ready.pop();
        for (std::size_t c : in_scc[static_cast<std::size_t>(s)]) g.order.push_back(c);
        for (int t : dag[static_cast<std::size_t>(s)])
            if (--indeg[static_cast<std::size_t>(t)] == 0) ready.push({in_scc[static_cast<std::size_t>(t)].front(), t});
    }
    return g;
}

}  // namespace rotorsim::master
