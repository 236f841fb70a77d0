// Single-FMU runs of the built binary, checked against the closed-form answers of the test FMUs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

double num(const std::string& s) { return std::stod(s); }

TEST(RunFmu, FeedthroughMatchesClosedFormWithAllTypesAndSetValues) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--output", "out.csv", "--set", "k=2", "--set", "x0=1",
                             "--set", "u=3.5", "--set", "n=4", "--set", "b=true", "--set", "label=a,\"b\"",
                             "--record", "t_local"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::string csv = read_text(sb.cwd + "/out.csv");
    auto rows = csv_rows(csv);
    ASSERT_EQ(rows.size(), 12u) << csv;  // header + t = 0, 0.1, ..., 1
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,y,x,m,nb,tag,t_local");
    for (std::size_t i = 1; i < rows.size(); ++i) {
        double t = 0.1 * static_cast<double>(i - 1);
        EXPECT_NEAR(num(rows[i][0]), t, 1e-15);
        EXPECT_EQ(num(rows[i][1]), 3.5);                       // y = u (feedthrough)
        EXPECT_NEAR(num(rows[i][2]), 1 + 2 * t, 1e-12);        // x = x0 + k t
        EXPECT_EQ(rows[i][3], "8");                            // m = 2 n
        EXPECT_EQ(rows[i][4], "0");                            // nb = !b
        EXPECT_NEAR(num(rows[i].back()), t, 1e-15);            // recorded local
    }
    // The String output carries a comma and quotes: CSV-quoted, quotes doubled.
    EXPECT_NE(csv.find("\"a,\"\"b\"\"@4\""), std::string::npos) << csv;
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_EQ(Sandbox::listing(sb.cwd), std::vector<std::string>{"out.csv"});
}

TEST(RunFmu, WritesCsvToStdoutWithoutOutputOption) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.2"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "time,y,x,m,nb,tag\n0,0,0,0,1,\"hello@0\"\n0.1,0,0.1,0,1,\"hello@0\"\n0.2,0,0.2,0,1,\"hello@0\"\n");
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
}

TEST(RunFmu, CommunicationPointsStayOnTheGridOverManySteps) {
    // The FMU refuses a currentCommunicationPoint that drifted from its own time by > 1e-12
    // relative: accumulating t += h over 10000 steps of 1e-4 would drift by far more.
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--start", "0.5", "--stop", "1.5", "--step", "1e-4",
                             "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(rows.size(), 10002u);
    EXPECT_EQ(rows.back()[0], "1.5");
    EXPECT_NEAR(num(rows[5001][0]), 1.0, 1e-15);
    EXPECT_NEAR(num(rows.back()[2]), 1.0, 1e-12);  // x = k (t - t0) with t0 = 0.5
}

TEST(RunFmu, DiscardWithTerminatedIsANormalEarlyEnd) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Stairs"), "-o", "out.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("instance \"Stairs\" ended the simulation at t=0.55 (fmi2Discard with fmi2Terminated); "
                         "last row at t=0.5"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("[Stairs] fmi2Discard logStatusDiscard: end of the stairs"), std::string::npos) << r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(rows.size(), 7u);  // header + 0 .. 0.5
    EXPECT_EQ(rows.back()[0], "0.5");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(RunFmu, StairsSetStopLaterRunsToTheEndAndCountsSteps) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Stairs"), "--set", "stop_at=10", "--stop", "3", "--step", "0.5", "-o",
                             "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_EQ(rows.back(), (std::vector<std::string>{"3", "3"}));
    EXPECT_EQ(rows[4], (std::vector<std::string>{"1.5", "1"}));
}

TEST(RunFmu, ErrorMidRunKeepsRowsWrittenBeforeItAndCleansUp) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Failing"), "--set", "fail_at=0.35", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("rotorsim-master: " + test_fmu("Failing") +
                         ": instance \"Failing\": fmi2DoStep(t=0.30000000000000004, h=0.09999999999999998): returned "
                         "fmi2Error\n"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("[Failing] fmi2Error logStatusError: deliberate failure"), std::string::npos) << r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(rows.size(), 5u);  // header + 0, 0.1, 0.2, 0.3
    EXPECT_NEAR(num(rows.back()[1]), 0.3, 1e-15);
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(RunFmu, LogOptionEnablesDebugLoggingAndPassesAFileUriToResources) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.1", "--log", "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto pos = r.err.find("[Feedthrough] fmi2OK logAll: instantiated with resources file://" + sb.tmp + "/rotorsim-");
    EXPECT_NE(pos, std::string::npos) << r.err;
    EXPECT_NE(r.err.find("/resources\n"), std::string::npos) << r.err;
    // Without --log the FMU stays quiet.
    auto q = run_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.1", "-o", "out.csv"});
    EXPECT_EQ(q.err, "");
}

TEST(RunFmu, TestFmusExportExactlyThe34Functions) {
    for (const char* name : {"Feedthrough", "Stairs", "Failing", "Crashing", "Hanging"}) {
        std::string cmd = "nm -D --defined-only " + test_so(name) + " | awk '$2 == \"T\" {print $3}' | sort";
        FILE* p = popen(cmd.c_str(), "r");
        ASSERT_NE(p, nullptr);
        std::string out;
        char buf[256];
        while (fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
        int n = 0;
        for (char c : out) n += c == '\n';
        EXPECT_EQ(n, 34) << name << ":\n" << out;
        EXPECT_EQ(out.find("vr_out_of_range"), std::string::npos);
        EXPECT_NE(out.find("fmi2GetStringStatus\n"), std::string::npos);
    }
}

}  // namespace
