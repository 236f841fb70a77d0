#include <gtest/gtest.h>

#include "master/system_graph.hpp"

using namespace rotorsim::master;

namespace {

// One input u (index 1) and one output y (index 2); y depends on u when `feedthrough`.
ModelDescription block(bool feedthrough) {
    ModelDescription md;
    // Built with std::string temporaries: assigning string literals here trips GCC 12's
    // -Wrestrict false positive (GCC bug 105329) once inlined.
    ScalarVariable u, y;
    u.name = std::string(1, 'u');
    u.causality = std::string("input");
    y.name = std::string(1, 'y');
    y.causality = std::string("output");
    md.variables = {u, y};
    OutputDependency od;
    od.index = 2;
    od.dependencies = feedthrough ? std::vector<std::size_t>{1} : std::vector<std::size_t>{};
    md.outputs = {od};
    return md;
}

Link link(std::size_t a, std::size_t b) {
    Link l;
    l.src = {a, 1};
    l.dst = {b, 0};
    return l;
}

}  // namespace

TEST(SystemGraph, OrdersSourcesBeforeSinksWhateverTheDeclarationOrder) {
    ModelDescription a = block(true), b = block(true), c = block(false);
    // c -> a -> b, declared a, b, c.
    auto g = analyse_system({&a, &b, &c}, {"a", "b", "c"}, {link(2, 0), link(0, 1)});
    EXPECT_EQ(g.order, (std::vector<std::size_t>{2, 0, 1}));
    EXPECT_TRUE(g.loops.empty());
}

TEST(SystemGraph, CycleThroughAStateIsNotAnAlgebraicLoop) {
    ModelDescription a = block(false), b = block(true);
    auto g = analyse_system({&a, &b}, {"a", "b"}, {link(0, 1), link(1, 0)});
    EXPECT_TRUE(g.loops.empty());
    EXPECT_EQ(g.order.size(), 2u);
}

TEST(SystemGraph, FeedthroughCycleIsAnAlgebraicLoop) {
    ModelDescription a = block(true), b = block(true), c = block(false);
    auto g = analyse_system({&a, &b, &c}, {"a", "b", "c"}, {link(0, 1), link(1, 0), link(1, 2)});
    ASSERT_EQ(g.loops.size(), 1u);
    EXPECT_EQ(g.loops[0].size(), 4u);
    EXPECT_EQ(g.order, (std::vector<std::size_t>{0, 1, 2}));
    // The components the loop runs through (the loop solver's block): not c, which it only feeds.
    ASSERT_EQ(g.loop_components.size(), 1u);
    EXPECT_EQ(g.loop_components[0], (std::vector<std::size_t>{0, 1}));
}

TEST(SystemGraph, AbsentDependenciesMeanDependsOnAllInputs) {
    ModelDescription a = block(true), b = block(true);
    b.outputs[0].dependencies.reset();
    auto g = analyse_system({&a, &b}, {"a", "b"}, {link(0, 1), link(1, 0)});
    EXPECT_EQ(g.loops.size(), 1u);
}
