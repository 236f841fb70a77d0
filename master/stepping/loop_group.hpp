#pragma once
// The components on algebraic loops, grouped so that each group is solved as one block: the
// components of loops that share a component form one group. Its unknowns are every Real input
// of a member fed by another member (or itself): after the solve, each of them equals what its
// connection delivers. loop_solver.hpp says why initialization and the steps differ.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "master/stepping/exchange.hpp"
#include "master/stepping/loop_solver.hpp"
#include "master/system_graph.hpp"

namespace rotorsim::master::stepping {

struct LoopUnknown {
    std::size_t comp;      // the member whose input it is
    std::size_t transfer;  // index into that member's init_in or step_in
    std::string name;      // "B.u"
};

struct LoopGroup {
    std::vector<std::size_t> members;  // in stepping order
    std::vector<LoopUnknown> init_unknowns, step_unknowns;
    std::vector<std::string> loops;    // the loops' paths "A.u -> A.y -> B.u -> B.y -> A.u"
    std::vector<std::string> no_state; // members that cannot get and set their FMU state
    bool iterate_steps = false;        // solved at every step (every member can roll back)
    std::vector<fmi2FMUstate> saved;   // per member: its state at the start of the step
    std::vector<double> init_jacobian, step_jacobian;  // Newton matrices kept between solves
    std::size_t solves = 0, evaluations = 0;
    int most_iterations = 0;
};

// The groups of `graph`'s loops; `order` is the stepping order. The transfers of `comps` must
// have been built from `s.links` in order (cosim.cpp does).
std::vector<LoopGroup> find_loop_groups(const Scenario& s, const SystemGraph& graph, const std::vector<Comp>& comps);

// Initialization mode: the member inputs and outputs are made consistent by set/get iteration
// (allowed in initialization mode). The members' other inputs are transferred as usual.
void solve_group_at_init(LoopGroup& g, std::vector<Comp>& comps, const LoopOptions& opt, const Watcher& watched,
                         const std::string& where, double t0);

// One communication step [t, t + h] of the group, repeated from the members' states saved at t
// until the inputs held over the step equal what the connections deliver at t + h.
// `step(member)` makes the member's fmi2DoStep (false: it ended the simulation).
void solve_group_step(LoopGroup& g, std::vector<Comp>& comps, const LoopOptions& opt, const Watcher& watched,
                      const std::string& where, double t, double h, const std::function<bool(std::size_t)>& step);

}  // namespace rotorsim::master::stepping
