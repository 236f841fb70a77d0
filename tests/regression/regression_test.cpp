// Refactor regression (issue 10): the Puma and Bo105 trim tables (0-80 m/s), linear models, FMU
// interface and a 10 s FMU run, recomputed with the current code, must reproduce the references
// stored from the code before the component-library refactor to 1e-12 relative (see
// regression_series.hpp for the exact rule). Names, flags and the FMU's value references,
// causalities and variabilities must match exactly.
//
// How much rounding this rule tolerates (measured when the references were stored, by changing
// the mass by one ulp, 2.2e-16 relative, a stand-in for a refactor that rounds differently):
//  * the raw trim residuals (residual.* in <vehicle>_trim.txt, 1e-16 to 3e-10: what Newton left
//    over) moved by up to 7 %, and the Puma FMU's trim_residual output by 5.7 times its value: they
//    pass only if the refactored code rounds bit for bit like the old one;
//  * the trimmed states moved by up to 9.6e-13 (Puma state.lambda1s; Bo105 3.6e-13), the linear
//    models by 2.4e-13, the FMU run's other outputs by 1.6e-14.
// So the trim tables pass a refactor that changes rounding only just, and their residuals not at
// all. If residuals are the only mismatches after the refactor, the refactor changed rounding,
// not results: decide about this test then, but do not regenerate the references to pass.
//
// Decided in issue 17 (the vectorised rotor, whose atan2, sums and blade trigonometry round
// differently from the scalar loop): every value is still compared to 1e-12 relative, but the
// residual series (residual.* and output.trim_residual: what Newton left over, 1e-16 to 3e-10,
// round-off of equations driven to zero) are compared by magnitude: each entry at most
// kResidualGrowth (10) times max(the reference series' largest, kResidualFloor = 1e-14; see
// regression_series.hpp). A trim that converged less well or to another point fails that or the
// 1e-12 test of its states. Measured with the vectorised rotor and airframe atan2: the residual
// maxima of the trim tables changed by factors 0.6-3, the FMU's trim_residual output went from
// 6.7e-16 to 7.1e-15 (both round-off of weighted residuals of order 1); states and outputs moved
// by at most 8.4e-13 relative (trim state.lambda1s, in line with the 9.6e-13 a one-ulp mass change
// gives), everything else by 4e-14 or less.
//
// On a mismatch: the recomputed values are in <build>/tests/regression/actual/<file>, to diff
// against tests/regression/references/<file>. Fix the code, not the references.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "regression_cases.hpp"

using namespace rotorsim::regression;

namespace {

class RefactorRegression : public testing::TestWithParam<CaseId> {};

// What Newton left over (see the header comment): compared by magnitude.
bool is_residual_series(const std::string& name) {
    return name.rfind("residual.", 0) == 0 || name == "output.trim_residual";
}

}  // namespace

TEST_P(RefactorRegression, reproduces_the_pre_refactor_results_to_1e_12_relative) {
    const CaseId& c = GetParam();
    const auto reference = read_series_file(std::string(ROTORSIM_REGRESSION_REFERENCE_DIR) + "/" + c.file());
    ASSERT_FALSE(reference.empty()) << c.file() << " holds no series";

    const auto t0 = std::chrono::steady_clock::now();
    const auto actual = compute(c);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const std::filesystem::path actual_dir = ROTORSIM_REGRESSION_ACTUAL_DIR;
    std::filesystem::create_directories(actual_dir);
    {
        std::ofstream out(actual_dir / c.file());
        write_series(out, {"recomputed by regression_test (compare with tests/regression/references/" + c.file() + ")"},
                     actual);
    }

    // The FMUs may gain variables (issue 10 added the tail rotor's mu_n and branch outputs); every
    // variable of the reference must still be there with its name, value reference, causality,
    // variability and values.
    const bool fmu_case = c.name == "fmu_interface" || c.name == "fmu_run";
    const Comparison cmp = compare_series(reference, actual, kRelativeTolerance, 20, fmu_case, is_residual_series);
    std::printf("%s: %zu series, %zu entries compared, largest relative deviation %.3g%s%s, computed in %.2f s\n",
                c.file().c_str(), reference.size(), cmp.compared, cmp.worst_relative,
                cmp.worst_where.empty() ? "" : " at ", cmp.worst_where.c_str(), seconds);
    std::string report;
    for (const auto& m : cmp.messages) report += "  " + m + "\n";
    EXPECT_TRUE(cmp.ok()) << cmp.mismatches << " mismatches against " << c.file() << "; the first:\n"
                          << report << "recomputed values: " << (actual_dir / c.file()).string();
}

INSTANTIATE_TEST_SUITE_P(PumaAndBo105, RefactorRegression, testing::ValuesIn(all_cases()),
                         [](const auto& info) { return info.param.vehicle + "_" + info.param.name; });

// The comparison itself: it must see a change of one stored number by 1e-9 relative (the size of
// a real physics change far below anything plotted) and accept 1e-13; zeros in a series are
// judged against the series' scale; names, flags and strings must match exactly.
TEST(RegressionComparison, sees_a_1e_9_change_of_one_entry_and_accepts_1e_13) {
    const std::vector<NamedSeries> ref = {NamedSeries::real("x", {1.0, -2.5, 0.0, 3e-3}),
                                          NamedSeries::exact("flag", {1, 0}),
                                          NamedSeries::strings("names", {"u", "w"})};
    auto changed = [&](double rel) {
        auto a = ref;
        a[0].values[3] *= 1.0 + rel;
        return a;
    };
    EXPECT_TRUE(compare_series(ref, ref).ok());
    EXPECT_TRUE(compare_series(ref, changed(1e-13)).ok());
    const auto c = compare_series(ref, changed(1e-9));
    EXPECT_FALSE(c.ok());
    ASSERT_FALSE(c.messages.empty());
    EXPECT_NE(c.messages[0].find("x[3]"), std::string::npos) << c.messages[0];
    // A zero entry may move by 1e-12 of the series' largest magnitude (2.5), not more.
    auto z = ref;
    z[0].values[2] = 2.0e-12;
    EXPECT_TRUE(compare_series(ref, z).ok());
    z[0].values[2] = 3.0e-12;
    EXPECT_FALSE(compare_series(ref, z).ok());
    auto f = ref;
    f[1].values[0] = 0;
    EXPECT_FALSE(compare_series(ref, f).ok());
    auto s = ref;
    s[2].text[1] = "v";
    EXPECT_FALSE(compare_series(ref, s).ok());
    auto missing = ref;
    missing.pop_back();
    EXPECT_FALSE(compare_series(ref, missing).ok());
    auto added = ref;
    added.push_back(NamedSeries::real("extra", {1}));
    EXPECT_FALSE(compare_series(ref, added).ok());
    // The text format reads back bit for bit (17 significant digits).
    const std::vector<NamedSeries> odd = {NamedSeries::real("y", {0.1, 1.0 / 3.0, -1e-300, 6.02214076e23, std::nan("")})};
    std::stringstream io;
    write_series(io, {"header"}, odd);
    const auto back = read_series(io, "stream");
    ASSERT_EQ(back.size(), 1u);
    ASSERT_EQ(back[0].values.size(), 5u);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(back[0].values[i], odd[0].values[i]);
    EXPECT_TRUE(std::isnan(back[0].values[4]));
}

TEST(RegressionComparison, judges_a_residual_series_by_magnitude_up_to_10_times_its_largest_entry_or_the_floor) {
    // A residual series (what an iteration left over) is judged by magnitude: it may change by any
    // amount up to kResidualGrowth times the reference series' largest entry, not beyond.
    const std::vector<NamedSeries> res = {NamedSeries::real("residual.u", {1e-15, -3e-12, 0.0})};
    auto is_residual = [](const std::string& n) { return n.rfind("residual.", 0) == 0; };
    auto r2 = res;
    r2[0].values = {-2e-11, 1e-16, 2.9e-11};
    EXPECT_FALSE(compare_series(res, r2).ok());  // by value it differs
    EXPECT_TRUE(compare_series(res, r2, kRelativeTolerance, 20, false, is_residual).ok());
    r2[0].values[2] = 3.1e-11;
    EXPECT_FALSE(compare_series(res, r2, kRelativeTolerance, 20, false, is_residual).ok());
    // A reference at the round-off floor: growth is judged against the floor (1e-14) instead.
    const std::vector<NamedSeries> tiny = {NamedSeries::real("residual.w", {6.7e-16})};
    auto t2 = tiny;
    t2[0].values[0] = 7.1e-15;
    EXPECT_TRUE(compare_series(tiny, t2, kRelativeTolerance, 20, false, is_residual).ok());
    t2[0].values[0] = 1.1e-13;
    EXPECT_FALSE(compare_series(tiny, t2, kRelativeTolerance, 20, false, is_residual).ok());
    r2[0].values[2] = std::nan("");
    EXPECT_FALSE(compare_series(res, r2, kRelativeTolerance, 20, false, is_residual).ok());
}
