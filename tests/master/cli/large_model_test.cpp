// A modelDescription the size Modelica tools export (hundreds of thousands of variables) must load
// in memory proportional to what the master keeps per variable, not to a DOM of the whole file.
#include <gtest/gtest.h>

#include <malloc.h>

#include "../test_support.hpp"

using namespace master_test;

namespace {

// Peak RSS per variable above the plain Feedthrough run, measured in Release with
// master_make_large_fmu: with the libxml2 DOM 2.6 kB at 100,000 variables and 2.3 kB at 400,000
// (946 MB); streamed ~490 bytes at both (199 MB at 400,000), 352 of them the ScalarVariable struct.
// 1000 bytes is twice the streamed figure and under the ~1.5 kB per variable of the DOM alone.
constexpr long kMaxBytesPerVariable = 1000;
constexpr std::size_t kExtraVariables = 100000;  // 17 MB of XML; the run takes ~0.5 s in Release

TEST(LargeModel, HundredThousandVariablesLoadInBoundedMemoryPerVariable) {
    Sandbox sb;
    write_fmu(sb.files + "/large.fmu", large_model_description(kExtraVariables), "Feedthrough", "Feedthrough");
    // A forked child's peak RSS starts at this process's RSS at the fork (the pages are shared
    // until exec), so give the ~50 MB of freed XML and zip buffers back to the system first.
    malloc_trim(0);
    RunOutput small = run_master(sb, {"run", test_fmu("Feedthrough"), "--output", "small.csv", "--no-progress"});
    ASSERT_EQ(small.code, 0) << small.err;
    RunOutput large = run_master(sb, {"run", sb.files + "/large.fmu", "--output", "large.csv", "--no-progress"});
    ASSERT_EQ(large.code, 0) << large.err;

    // It really loaded and ran: Feedthrough's 5 outputs plus one extra output (an alias of x) per
    // 100 variables, each recorded; the aliases read the same values as x.
    auto rows = csv_rows(read_text(sb.cwd + "/large.csv"));
    ASSERT_EQ(rows.size(), 12u);
    ASSERT_EQ(rows[0].size(), 1 + 5 + kExtraVariables / 100);
    EXPECT_EQ(rows[0][2], "x");
    EXPECT_EQ(rows[0].back(), "engine.stage[100].elem[901].y");
    for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i].back(), rows[i][2]);

#if ROTORSIM_SANITIZED
    // ASan's shadow memory and quarantine and UBSan's runtime inflate RSS by a factor that has
    // nothing to do with the parser; the run above still checks that the file loads.
    GTEST_SKIP() << "peak RSS not meaningful under ASan/UBSan";
#else
    const long per_variable = (large.max_rss_kb - small.max_rss_kb) * 1024 / static_cast<long>(kExtraVariables);
    EXPECT_LT(per_variable, kMaxBytesPerVariable)
        << "peak RSS " << large.max_rss_kb << " kB with " << kExtraVariables << " extra variables, "
        << small.max_rss_kb << " kB without";
    RecordProperty("bytes_per_variable", static_cast<int>(per_variable));
#endif
}

}  // namespace
