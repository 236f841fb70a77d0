#pragma once
// The data-flow graph of a system: which component must step before which (Gauss-Seidel order)
// and which connections close a real algebraic loop (a cycle through direct feedthrough,
// known from ModelStructure/Outputs/@dependencies; an absent list means "depends on all").
#include <string>
#include <vector>

#include "master/model_description.hpp"
#include "master/scenario.hpp"

namespace rotorsim::master {

struct SystemGraph {
    // Components in stepping order: sources before the components they feed; components on a
    // cycle keep their declaration order (the later one then sees the earlier one's new
    // outputs, the earlier one the later one's previous outputs).
    std::vector<std::size_t> order;
    // Each algebraic loop as the variables on it, e.g. {"A.y", "B.u", "B.y", "A.u"}.
    std::vector<std::vector<std::string>> loops;
    // For each loop (same order), the components its variables belong to, ascending.
    std::vector<std::vector<std::size_t>> loop_components;
};

SystemGraph analyse_system(const std::vector<const ModelDescription*>& mds, const std::vector<std::string>& names,
                           const std::vector<Link>& links);

}  // namespace rotorsim::master
