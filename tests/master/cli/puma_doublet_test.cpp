// Issue 14's check on a real FMU: a doublet on the Puma's longitudinal cyclic given as an event
// gives the same response as the same input given by --input (the trim value plus the doublet
// at every communication point, held), in every output column. The Puma starts trimmed at
// 40 m/s with the four controls held at its own trim (read from a 0.01 s run, as
// scenarios/robustness_sweep.sh does). The master links no physics: this test only runs
// rotorsim-master on the built Puma.fmu (MASTER_TEST_PUMA_FMU).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../test_support.hpp"

using namespace master_test;

namespace {

std::vector<std::string> puma_run(const std::vector<std::string>& controls) {
    std::vector<std::string> args{"run",   MASTER_TEST_PUMA_FMU, "--no-progress", "--set", "start_trimmed=true",
                                  "--set", "trim_speed=40"};
    const char* names[] = {"collective", "longitudinal_cyclic", "lateral_cyclic", "tail_collective"};
    for (std::size_t i = 0; i < controls.size(); ++i) {
        args.push_back("--set");
        args.push_back(std::string(names[i]) + "=" + controls[i]);
    }
    return args;
}

std::vector<std::string> append(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

}  // namespace

TEST(PumaDoublet, EventAndInputTableGiveTheSameResponse) {
    Sandbox sb;
    // The trim controls, from the FMU itself.
    auto r = run_master(sb, append(puma_run({}), {"--stop", "0.01", "--step", "0.01", "-o", "trim.csv"}));
    ASSERT_EQ(r.code, 0) << r.err;
    auto trim = csv_rows(read_text(sb.cwd + "/trim.csv"));
    std::vector<std::string> controls;
    for (const char* n : {"trim_collective", "trim_longitudinal_cyclic", "trim_lateral_cyclic", "trim_tail_collective"})
        controls.push_back(trim.at(1).at(column(trim[0], n)));
    const double theta1s = std::stod(controls[1]);

    // 0.02 rad (1.15 deg) for 0.5 s each way from t = 1 s, on the 0.01 s grid up to 5 s.
    const double h = 0.01, amplitude = 0.02;
    const int steps = 500, first = 100, swap = 150, last = 200;
    write_text(sb.files + "/doublet.events", "at 1 doublet longitudinal_cyclic amplitude 0.02 width 0.5\n");
    std::string table = "time,longitudinal_cyclic\n";
    for (int i = 0; i <= steps; ++i) {
        const double d = i >= first && i < swap ? amplitude : i >= swap && i < last ? -amplitude : 0;
        char line[96];
        std::snprintf(line, sizeof line, "%.17g,%.17g\n", i * h, theta1s + d);
        table += line;
    }
    write_text(sb.files + "/doublet.csv", table);

    const std::vector<std::string> grid{"--stop", "5", "--step", "0.01"};
    r = run_master(sb, append(append(puma_run(controls), grid), {"--events", sb.files + "/doublet.events", "-o",
                                                                  "events.csv"}));
    ASSERT_EQ(r.code, 0) << r.err;
    r = run_master(sb, append(append(puma_run(controls), grid), {"--input", sb.files + "/doublet.csv",
                                                                  "--input-interpolation", "hold", "-o", "table.csv"}));
    ASSERT_EQ(r.code, 0) << r.err;

    auto a = csv_rows(read_text(sb.cwd + "/events.csv"));
    auto b = csv_rows(read_text(sb.cwd + "/table.csv"));
    ASSERT_EQ(a.size(), static_cast<std::size_t>(steps + 2));
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a[0], b[0]);
    // Bit-identical: the same doubles reach the FMU at every step, so every column is the same text.
    for (std::size_t k = 1; k < a.size(); ++k)
        for (std::size_t c = 0; c < a[0].size(); ++c)
            ASSERT_EQ(a[k][c], b[k][c]) << a[0][c] << " at t = " << a[k][0];

    // The doublet did move the helicopter: the pitch rate stays at trim before it and swings after.
    const std::size_t q = column(a[0], "q");
    double before = 0, after = 0;
    for (std::size_t k = 1; k < a.size(); ++k) {  // row k is t = (k - 1) h; the doublet shows from row first + 2
        const double v = std::abs(std::stod(a[k][q]));
        if (k <= static_cast<std::size_t>(first) + 1) before = std::max(before, v);
        else after = std::max(after, v);
    }
    EXPECT_LT(before, 1e-3) << "pitch rate before the doublet";
    EXPECT_GT(after, 1e-2) << "pitch rate after the doublet";
}
