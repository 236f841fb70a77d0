// rotorsim-master sweep (issue 14): a grid, a table and Monte Carlo samples of one scenario, run
// as separate processes on local cores or MPI ranks, summarised in one table. Checked against
// separate `run`s of the same settings (results bit for bit), against the closed-form response
// of the Feedthrough FMU (x = x0 + k t), and with runs that crash, hang and fail.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

// Columns of a summary or result CSV by name.
struct SummaryTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::size_t col(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        ADD_FAILURE() << "no column " << name;
        return 0;
    }
    const std::string& at(std::size_t row, const std::string& name) const { return rows.at(row).at(col(name)); }
};

// RFC 4180 records (the summary quotes reasons, which carry commas).
std::vector<std::vector<std::string>> records(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
            else if (c == '"') quoted = false;
            else field += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            row.push_back(field);
            field.clear();
        } else if (c == '\n') {
            row.push_back(field);
            field.clear();
            rows.push_back(row);
            row.clear();
        } else {
            field += c;
        }
    }
    return rows;
}

SummaryTable summary_table(const std::string& text) {
    auto rows = records(text);
    SummaryTable t;
    if (rows.empty()) return t;
    t.header = rows[0];
    t.rows.assign(rows.begin() + 1, rows.end());
    return t;
}

// The 24-run grid of the issue's check: k = 1..4 by x0 = 0, 0.5, ..., 2.5 on Feedthrough.
const std::vector<std::string> kGrid = {"--vary", "k=1:4", "--vary", "x0=0:0.5:2.5", "--metric", "x_final=final(x)",
                                        "--metric", "x_mean=mean(x)", "--metric", "t_cross=time_when(x > 3)",
                                        "--metric", "y_rms=rms(y)", "--pass", "x_final > 3"};

const char* kFaultSsd = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="faults">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="Good" source="resources/Feedthrough.fmu"/>
      <ssd:Component name="Crash" source="resources/Crashing.fmu"/>
      <ssd:Component name="Hang" source="resources/Hanging.fmu"/>
      <ssd:Component name="Fail" source="resources/Failing.fmu"/>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="org.example.rotorsim">
        <rs:Stepping xmlns:rs="urn:example:rotorsim:ssp" stepSize="0.1"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";

}  // namespace

TEST(Sweep, GridWithTwoJobsGivesTheRowsOfSeparateRuns) {
    Sandbox sb;
    const std::string results = sb.files + "/runs";
    auto r = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "--jobs", "2", "--results", results, "-o",
                                  sb.files + "/summary.csv"},
                                 with(kGrid, {"--", "--set", "u=0.5"})));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("24 of 24 runs made: 24 ok; 15 pass"), std::string::npos) << r.err;
    SummaryTable t = summary_table(read_text(sb.files + "/summary.csv"));
    ASSERT_EQ(t.rows.size(), 24u);
    EXPECT_EQ(t.header, (std::vector<std::string>{"run", "k", "x0", "status", "reason", "x_final", "x_mean", "t_cross",
                                                  "y_rms", "pass"}));
    for (std::size_t i = 0; i < 24; ++i) {
        // Run order: the first --vary slowest.
        const double k = 1 + static_cast<double>(i / 6), x0 = 0.5 * static_cast<double>(i % 6);
        EXPECT_EQ(t.at(i, "run"), std::to_string(i));
        EXPECT_EQ(std::stod(t.at(i, "k")), k);
        EXPECT_EQ(std::stod(t.at(i, "x0")), x0);
        EXPECT_EQ(t.at(i, "status"), "ok");
        // x = x0 + k t on [0, 1]: final x0 + k, time average x0 + k/2 (exact for a linear signal
        // under the trapezoidal rule), y = u = 0.5 throughout.
        EXPECT_NEAR(std::stod(t.at(i, "x_final")), x0 + k, 1e-12);
        EXPECT_NEAR(std::stod(t.at(i, "x_mean")), x0 + k / 2, 1e-12);
        EXPECT_NEAR(std::stod(t.at(i, "y_rms")), 0.5, 1e-15);
        EXPECT_EQ(t.at(i, "pass"), x0 + k > 3 ? "true" : "false");
        // The first communication point (h = 0.1) where x > 3, if any.
        if (x0 + k > 3 + 1e-9) {
            double first = std::ceil((3 - x0) / k * 10 + 1e-9) / 10;
            if (x0 > 3) first = 0;  // (never: x0 <= 2.5)
            EXPECT_NEAR(std::stod(t.at(i, "t_cross")), first, 1e-12) << "run " << i;
        } else {
            EXPECT_EQ(t.at(i, "t_cross"), "") << "run " << i;
        }
        // The run's full result is exactly what `run` gives alone with the same settings.
        Sandbox alone;
        auto a = run_master(alone, {"run", test_fmu("Feedthrough"), "--no-progress", "--set", "u=0.5", "-o",
                                    alone.files + "/r.csv", "--set", "k=" + t.at(i, "k"), "--set", "x0=" + t.at(i, "x0")});
        ASSERT_EQ(a.code, 0) << a.err;
        char name[32];
        std::snprintf(name, sizeof name, "/run_%02zu.csv", i);
        EXPECT_EQ(read_text(results + name), read_text(alone.files + "/r.csv")) << "run " << i;
    }
    // Nothing of the sweep's own is left in TMPDIR.
    EXPECT_TRUE(becomes_empty(sb.tmp, 5));
}

TEST(Sweep, SummaryDoesNotDependOnTheNumberOfJobs) {
    Sandbox sb;
    auto one = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "--jobs", "1", "--no-progress"}, kGrid));
    auto two = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "--jobs", "2", "--no-progress"}, kGrid));
    ASSERT_EQ(one.code, 0) << one.err;
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(one.out, two.out);
    EXPECT_EQ(summary_table(one.out).rows.size(), 24u);
}

TEST(Sweep, UnderMpiGivesTheIdenticalTable) {
#ifndef MASTER_MPIEXEC
    GTEST_SKIP() << "rotorsim-master built without MPI";
#else
    Sandbox sb;
    auto local = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "--jobs", "2", "--no-progress"}, kGrid));
    ASSERT_EQ(local.code, 0) << local.err;
    // mpirun refuses root unless told; CI containers run as root.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    const std::string out = sb.files + "/mpi.csv";
    std::string cmd = std::string(MASTER_MPIEXEC) + " -n 3 --oversubscribe " + ROTORSIM_MASTER_EXE + " sweep " +
                      test_fmu("Feedthrough") + " --no-progress -o " + out;
    for (const auto& a : kGrid) cmd += " '" + a + "'";
    cmd += " > " + sb.files + "/mpi.log 2>&1";
    int rc = std::system(cmd.c_str());
    ASSERT_EQ(rc, 0) << read_text(sb.files + "/mpi.log");
    EXPECT_EQ(read_text(out), local.out);
#endif
}

TEST(Sweep, CrashHangAndFailureAreRecordedWhileTheOthersComplete) {
    Sandbox sb;
    fs::create_directories(sb.files + "/resources");
    for (const char* f : {"Feedthrough", "Crashing", "Hanging", "Failing"})
        fs::copy_file(test_fmu(f), sb.files + "/resources/" + f + ".fmu");
    write_text(sb.files + "/faults.ssd", kFaultSsd);
    write_text(sb.files + "/variants.csv",
               "label,Crash.crash_at,Hang.hang_at,Fail.fail_at\n"
               "nominal,,,\n"
               "segfault,0.35,,\n"
               "endless loop,,0.35,\n"
               "fmi2Error,,,0.35\n"
               "nominal again,,,\n");
    auto r = run_master(sb, {"sweep", sb.files + "/faults.ssd", "--table", sb.files + "/variants.csv", "--timeout", "2",
                             "--jobs", "2", "--metric", "t_end=final(time)", "--no-progress", "-o",
                             sb.files + "/summary.csv", "--", "--set", "Crash.crash_at=10", "--set", "Hang.hang_at=10",
                             "--set", "Fail.fail_at=10"});
    ASSERT_EQ(r.code, 0) << r.err;
    SummaryTable t = summary_table(read_text(sb.files + "/summary.csv"));
    ASSERT_EQ(t.rows.size(), 5u);
    EXPECT_EQ(t.at(0, "label"), "nominal");
    EXPECT_EQ(t.at(0, "status"), "ok");
    EXPECT_EQ(t.at(0, "t_end"), "1");
#if ROTORSIM_SANITIZED && !defined(__clang__)
    // gcc's sanitizers report the null store themselves and end the process with
    // exit code 1 (halt_on_error=1 in tests/run.sh): a failed run.
    const bool crashed = false;
    EXPECT_EQ(t.at(1, "status"), "failed");
    EXPECT_NE(t.at(1, "reason"), "");
#elif ROTORSIM_SANITIZED
    // clang's (the sanitizer stage of tests/run.sh) leaves the store to ASan's SEGV handler, which
    // reports and aborts (abort_on_error=1): a crashed run.
    const bool crashed = true;
    EXPECT_EQ(t.at(1, "status"), "crashed");
    EXPECT_NE(t.at(1, "reason").find("signal 6"), std::string::npos) << t.at(1, "reason");
#else
    const bool crashed = true;
    EXPECT_EQ(t.at(1, "status"), "crashed");
    EXPECT_NE(t.at(1, "reason").find("signal 11"), std::string::npos) << t.at(1, "reason");
#endif
    EXPECT_EQ(t.at(2, "status"), "timeout");
    EXPECT_NE(t.at(2, "reason").find("--timeout"), std::string::npos) << t.at(2, "reason");
    EXPECT_EQ(t.at(3, "status"), "failed");
    EXPECT_NE(t.at(3, "reason").find("fmi2DoStep"), std::string::npos) << t.at(3, "reason");
    // The failed runs' metrics come from the rows they wrote before the fault (t = 0.3).
    EXPECT_EQ(t.at(1, "t_end"), "0.30000000000000004");
    EXPECT_EQ(t.at(3, "t_end"), "0.30000000000000004");
    EXPECT_EQ(t.at(4, "status"), "ok");
    EXPECT_NE(r.err.find(crashed ? "5 of 5 runs made: 2 ok, 1 failed, 1 crashed, 1 timeout"
                                 : "5 of 5 runs made: 2 ok, 2 failed, 1 timeout"),
              std::string::npos)
        << r.err;
    // Every run's temporary folder is gone, the hung one's too.
    EXPECT_TRUE(becomes_empty(sb.tmp, 10));
}

TEST(Sweep, OnlyReproducesOneMonteCarloRunBitForBit) {
    Sandbox sb;
    const std::vector<std::string> mc = {"--samples", "10", "--seed", "2026", "--dist", "k=uniform(0.5,2)",
                                         "--dist", "x0=normal(1,0.25)", "--dist", "label=list(a,b,c)",
                                         "--metric", "x_final=final(x)", "--no-progress"};
    auto all = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "--results", sb.files + "/all"}, mc));
    auto one = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "--only", "7", "--results", sb.files + "/one"}, mc));
    ASSERT_EQ(all.code, 0) << all.err;
    ASSERT_EQ(one.code, 0) << one.err;
    SummaryTable ta = summary_table(all.out), to = summary_table(one.out);
    ASSERT_EQ(ta.rows.size(), 10u);
    ASSERT_EQ(to.rows.size(), 1u);
    EXPECT_EQ(to.rows[0], ta.rows[7]);
    EXPECT_EQ(read_text(sb.files + "/one/run_7.csv"), read_text(sb.files + "/all/run_7.csv"));
    // The samples differ from run to run and lie where their distributions put them.
    for (std::size_t i = 0; i < 10; ++i) {
        double k = std::stod(ta.at(i, "k"));
        EXPECT_GE(k, 0.5);
        EXPECT_LT(k, 2.0);
        EXPECT_NEAR(std::stod(ta.at(i, "x_final")), std::stod(ta.at(i, "x0")) + k, 1e-12);
        if (i > 0) {
            EXPECT_NE(ta.at(i, "k"), ta.at(i - 1, "k"));
        }
    }
    // Another seed, other values.
    auto other = run_master(sb, {"sweep", test_fmu("Feedthrough"), "--samples", "10", "--seed", "2027", "--dist",
                                 "k=uniform(0.5,2)", "--no-progress"});
    EXPECT_NE(summary_table(other.out).at(7, "k"), ta.at(7, "k"));
}

TEST(Sweep, BadInputIsRefusedBeforeAnyRun) {
    Sandbox sb;
    const std::string out = sb.files + "/summary.csv";
    struct Case {
        std::vector<std::string> args;
        const char* message;
    };
    const std::vector<Case> cases = {
        {{"--vary", "kk=1,2"}, "kk"},
        {{"--vary", "k=1,banana"}, "banana"},
        {{"--vary", "k=3:1"}, "hi is below lo"},
        {{"--vary", "k=1,2", "--metric", "bad"}, "--metric bad"},
        {{"--vary", "k=1,2", "--metric", "a=final(x"}, "--metric a=final(x"},
        {{"--vary", "k=1,2", "--metric", "a=median(x)"}, "unknown function"},
        {{"--vary", "k=1,2", "--pass", "nothing > 1"}, "nothing"},
        {{"--dist", "k=uniform(2,1)", "--samples", "3"}, "a < b"},
        {{"--dist", "k=uniform(0,1)"}, "--samples"},
        {{"--vary", "k=1,2", "--only", "2"}, "--only 2"},
        {{}, "nothing to vary"},
        {{"--table", sb.files + "/missing.csv"}, "missing.csv"},
    };
    for (const auto& c : cases) {
        auto r = run_master(sb, with({"sweep", test_fmu("Feedthrough"), "-o", out, "--no-progress"}, c.args));
        EXPECT_EQ(r.code, 1) << c.message << ": " << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.message;
    }
    // A metric on a column no result has: the sweep stops at the first run, saying so.
    auto r = run_master(sb, {"sweep", test_fmu("Feedthrough"), "--vary", "k=1:50", "--jobs", "1", "--metric",
                             "z=final(no_such_column)", "--no-progress", "-o", out});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no column \"no_such_column\""), std::string::npos) << r.err;
    EXPECT_LT(summary_table(read_text(out)).rows.size(), 50u);
    // An option the runs refuse (exit 2 in each): the sweep stops too.
    r = run_master(sb, {"sweep", test_fmu("Feedthrough"), "--vary", "k=1:50", "--jobs", "1", "--no-progress", "--",
                        "--no-such-option"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no-such-option"), std::string::npos) << r.err;
}
