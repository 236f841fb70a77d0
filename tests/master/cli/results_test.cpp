// Result files of the built binary: MAT-files read back with libmatio against the CSV of the same
// run, --output-interval's rows, --record/--record-only patterns, and what failures leave.
#include <gtest/gtest.h>

#include <csignal>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "../mat_read.hpp"
#include "../test_support.hpp"
#include "master/mat_writer.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

// Two Feedthrough components: A.x drives B.u, B.y is the system output "out".
const char* kSystem = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="pair">
  <ssd:System name="root">
    <ssd:Connectors>
      <ssd:Connector name="out" kind="output"><ssc:Real/></ssd:Connector>
    </ssd:Connectors>
    <ssd:Elements>
      <ssd:Component name="A" source="resources/Feedthrough.fmu">
        <ssd:Connectors><ssd:Connector name="x" kind="output"/></ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B" source="resources/Feedthrough.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="y" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="x" endElement="B" endConnector="u"/>
      <ssd:Connection startElement="B" startConnector="y" endConnector="out"/>
    </ssd:Connections>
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

std::string system_ssd(const Sandbox& sb) {
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu", fs::copy_options::overwrite_existing);
    write_text(sb.files + "/pair.ssd", kSystem);
    return sb.files + "/pair.ssd";
}

std::string unquote(const std::string& f) {
    return f.size() >= 2 && f.front() == '"' && f.back() == '"' ? f.substr(1, f.size() - 2) : f;
}

// Every CSV column, the time first, equals the MAT variable of the same name: exactly, as the
// CSV prints the shortest text that reads back to the same double.
void expect_mat_equals_csv(const std::string& mat, const std::string& csv_text) {
    auto rows = csv_rows(csv_text);
    ASSERT_GE(rows.size(), 2u);
    const auto& header = rows[0];
    auto contents = mat_contents(mat);
    ASSERT_EQ(contents.names.size(), header.size());
    for (std::size_t c = 0; c < header.size(); ++c) {
        const std::string name = c == 0 ? "time" : rotorsim::master::mat_variable_name(header[c]);
        // v5 keeps the column order; v7.3 (HDF5) lists a file's variables sorted by name.
        if (contents.version == 5) {
            EXPECT_EQ(contents.names[c], name);
        }
        if (rows[1][c].front() == '"') {
            auto values = mat_strings(mat, name);
            ASSERT_EQ(values.size(), rows.size() - 1) << name;
            for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(values[r - 1], unquote(rows[r][c])) << name << r;
        } else {
            auto values = mat_doubles(mat, name);
            ASSERT_EQ(values.size(), rows.size() - 1) << name;
            for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(values[r - 1], std::stod(rows[r][c])) << name << r;
        }
    }
}

TEST(Results, MatFileHoldsTheCsvsValuesColumnForColumn) {
    Sandbox sb;
    const std::string ssd = system_ssd(sb);
    std::vector<std::string> args{"run", ssd, "--step", "0.01", "--set", "A.k=0.7", "--set", "A.x0=0.1",
                                  "--set", "A.n=-3", "--set", "B.label=x y", "--record", "B.t_local"};
    auto csv = args, mat = args;
    csv.insert(csv.end(), {"-o", "r.csv"});
    mat.insert(mat.end(), {"-o", "r.mat"});
    auto rc = run_master(sb, csv), rm = run_master(sb, mat);
    ASSERT_EQ(rc.code, 0) << rc.err;
    ASSERT_EQ(rm.code, 0) << rm.err;
    EXPECT_EQ(rm.err, rc.err);  // the same warnings (unconnected inputs), nothing more
    const std::string text = read_text(sb.cwd + "/r.csv");
    EXPECT_EQ(text.substr(0, text.find('\n')),
              "time,A.y,A.x,A.m,A.nb,A.tag,B.y,B.x,B.m,B.nb,B.tag,root.out,B.t_local");
    EXPECT_EQ(csv_rows(text).size(), 102u);
    expect_mat_equals_csv(sb.cwd + "/r.mat", text);
    EXPECT_EQ(mat_contents(sb.cwd + "/r.mat").version, 5);
    EXPECT_EQ(mat_strings(sb.cwd + "/r.mat", "B_tag").back(), "x y@0");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Results, MatVersion73HoldsTheSameValues) {
    Sandbox sb;
    auto rc = run_master(sb, {"run", test_fmu("Feedthrough"), "--set", "k=0.3", "-o", "r.csv"});
    auto rm = run_master(sb, {"run", test_fmu("Feedthrough"), "--set", "k=0.3", "-o", "r.mat", "--mat-version", "7.3"});
    ASSERT_EQ(rc.code, 0) << rc.err;
    ASSERT_EQ(rm.code, 0) << rm.err;
    if (rm.err.find("could not create a MAT 7.3 file") != std::string::npos) GTEST_SKIP() << rm.err;
    EXPECT_EQ(rm.err, "");
    EXPECT_EQ(mat_contents(sb.cwd + "/r.mat").version, 73);
    expect_mat_equals_csv(sb.cwd + "/r.mat", read_text(sb.cwd + "/r.csv"));
}

TEST(Results, AFailingRunLeavesAMatFileWithTheRowsBeforeTheFailure) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Failing"), "--set", "fail_at=0.35", "-o", "out.mat"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(": instance \"Failing\": fmi2DoStep(t=0.30000000000000004, h=0.09999999999999998): returned "
                         "fmi2Error\n"),
              std::string::npos)
        << r.err;
    const std::string mat = sb.cwd + "/out.mat";
    EXPECT_EQ(mat_doubles(mat, "time"), (std::vector<double>{0, 0.1, 0.2, 0.30000000000000004}));
    EXPECT_EQ(mat_doubles(mat, "y"), (std::vector<double>{0, 0.1, 0.2, 0.30000000000000004}));
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Results, AWorkerCrashUnderIsolateLeavesAMatFileWithTheRowsBeforeIt) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Crashing"), "--isolate", "--stop", "1", "--step", "0.1", "-o", "out.mat"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("the worker process died"), std::string::npos) << r.err;
    const std::string mat = sb.cwd + "/out.mat";
    auto t = mat_doubles(mat, "time");
    ASSERT_EQ(t.size(), 6u);  // 0, 0.1, ..., 0.5: the crash is in the step from 0.5
    EXPECT_EQ(t.back(), 0.5);
    EXPECT_EQ(mat_doubles(mat, "y"), t);
}

TEST(Results, AnInterruptedRunLeavesAMatFileWithTheRowsCompleted) {
    Sandbox sb;
    int pid = start_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "1000", "--step", "1e-5", "-o", "out.mat"});
    const std::string mat = sb.cwd + "/out.mat";
    for (int i = 0; i < 1000 && !fs::exists(mat); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, SIGTERM);
    auto r = wait_master(sb, pid);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(": interrupted"), std::string::npos) << r.err;
    auto t = mat_doubles(mat, "time");
    auto x = mat_doubles(mat, "x");
    ASSERT_GT(t.size(), 10u);
    ASSERT_EQ(x.size(), t.size());
    for (std::size_t i = 0; i < t.size(); i += 997) EXPECT_EQ(t[i], 1e-5 * static_cast<double>(i));
    EXPECT_NEAR(x.back(), t.back(), 1e-9);  // x = k t with k = 1
}

TEST(Results, AMatRunKilledOutrightLeavesAFileWithNoVariables) {
    // Stated in the README: the rows of a MAT result are written when the run ends, so SIGKILL
    // (like a crash inside an in-process FMU) leaves the file that header() created, with nothing in it.
    Sandbox sb;
    int pid = start_master(sb, {"run", test_fmu("Hanging"), "--stop", "1", "--step", "0.1", "-o", "out.mat"});
    const std::string mat = sb.cwd + "/out.mat";
    for (int i = 0; i < 1000 && !fs::exists(mat); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // well inside the endless step at t = 0.5
    kill(pid, SIGKILL);
    auto r = wait_master(sb, pid);
    EXPECT_EQ(r.code, 128 + SIGKILL);
    auto c = mat_contents(mat);
    EXPECT_EQ(c.version, 5);
    EXPECT_TRUE(c.names.empty());
}

TEST(Results, ExpectComparesTheRowsOfAMatRun) {
    Sandbox sb;
    ASSERT_EQ(run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "ref.csv"}).code, 0);
    auto ok = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "r.mat", "--expect", "ref.csv"});
    EXPECT_EQ(ok.code, 0) << ok.err;
    auto bad = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "r.mat", "--set", "k=2", "--expect", "ref.csv"});
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("rotorsim-master: r.mat: column \"x\""), std::string::npos) << bad.err;
    EXPECT_EQ(mat_doubles(sb.cwd + "/r.mat", "x").back(), 2);
    EXPECT_EQ(Sandbox::listing(sb.cwd), (std::vector<std::string>{"r.mat", "ref.csv"}));
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Results, ColumnsThatWouldShareAMatVariableAreRefusedBeforeTheFileExists) {
    Sandbox sb;
    // Components "P.Q" and "P_Q": "P.Q.x" and "P_Q.x" both become P_Q_x.
    std::string ssd = kSystem;
    for (auto [from, to] : {std::pair{"\"A\"", "\"P.Q\""}, std::pair{"\"B\"", "\"P_Q\""}})
        while (ssd.find(from) != std::string::npos) ssd = replace(ssd, from, to);
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu");
    write_text(sb.files + "/pq.ssd", ssd);
    auto r = run_master(sb, {"run", sb.files + "/pq.ssd", "-o", "out.mat"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("rotorsim-master: out.mat: column \"P_Q.y\": MAT variable \"P_Q_y\" is taken by column "
                         "\"P.Q.y\" (leave one out with --record-only, or write .csv)\n"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
    // Leaving one component's columns out, it runs; CSV never minds.
    r = run_master(sb, {"run", sb.files + "/pq.ssd", "-o", "out.mat", "--record-only", "P_Q.*"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(mat_doubles(sb.cwd + "/out.mat", "P_Q_y").size(), 11u);
    EXPECT_EQ(run_master(sb, {"run", sb.files + "/pq.ssd", "-o", "out.csv"}).code, 0);
}

TEST(Results, UnknownExtensionsAndMisplacedMatVersionAreUsageErrors) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "out.txt"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "rotorsim-master: usage: --output out.txt: unknown result format (the extension must be .csv "
                     "or .mat)\n");
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "results"});
    EXPECT_EQ(r.code, 2);
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "out.csv", "--mat-version", "7.3"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "rotorsim-master: usage: --mat-version applies to a .mat --output only\n");
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "out.mat", "--mat-version", "6"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
    // Upper case is the same format.
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "OUT.MAT"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(mat_doubles(sb.cwd + "/OUT.MAT", "time").size(), 11u);
}

// ---- --output-interval ------------------------------------------------------------------------

TEST(Results, OutputIntervalKeepsTheRowsOnItsGridAndTheLastOne) {
    Sandbox sb;
    auto full = run_master(sb, {"run", test_fmu("Feedthrough"), "--step", "0.01", "--set", "k=0.7", "-o", "full.csv"});
    auto dec = run_master(sb, {"run", test_fmu("Feedthrough"), "--step", "0.01", "--set", "k=0.7", "-o", "dec.csv",
                               "--output-interval", "0.3"});
    ASSERT_EQ(full.code, 0) << full.err;
    ASSERT_EQ(dec.code, 0) << dec.err;
    auto all = csv_rows(read_text(sb.cwd + "/full.csv"));
    auto kept = csv_rows(read_text(sb.cwd + "/dec.csv"));
    ASSERT_EQ(all.size(), 102u);
    // Header, then steps 0, 30, 60, 90 (t = 0, 0.3, 0.6, 0.9 on the step grid) and the last row, t = 1.
    ASSERT_EQ(kept.size(), 6u);
    EXPECT_EQ(kept[0], all[0]);
    const std::size_t steps[] = {0, 30, 60, 90, 100};
    for (std::size_t j = 0; j < 5; ++j) EXPECT_EQ(kept[j + 1], all[steps[j] + 1]) << j;  // the same text, bit for bit
    EXPECT_EQ(kept.back()[0], "1");
    // The interval equal to the step keeps every row: byte for byte the default.
    auto same = run_master(sb, {"run", test_fmu("Feedthrough"), "--step", "0.01", "--set", "k=0.7", "-o", "same.csv",
                                "--output-interval", "0.01"});
    ASSERT_EQ(same.code, 0) << same.err;
    EXPECT_EQ(read_text(sb.cwd + "/same.csv"), read_text(sb.cwd + "/full.csv"));
}

TEST(Results, OutputIntervalKeepsTheLastRowOfAnEarlyEndAndOfAFailure) {
    Sandbox sb;
    // Stairs ends the run at t = 0.55 inside the step from 0.5: the last complete row is 0.5.
    auto r = run_master(sb, {"run", test_fmu("Stairs"), "-o", "s.csv", "--output-interval", "0.2"});
    EXPECT_EQ(r.code, 0) << r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/s.csv"));
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[1][0], "0");
    EXPECT_EQ(rows[2][0], "0.2");
    EXPECT_EQ(rows[3][0], "0.4");
    EXPECT_EQ(rows[4][0], "0.5");
    // Failing fails in the step from 0.3: rows 0, 0.2 from the grid, 0.3 as the last completed one.
    for (const char* out : {"f.csv", "f.mat"}) {
        r = run_master(sb, {"run", test_fmu("Failing"), "--set", "fail_at=0.35", "-o", out, "--output-interval", "0.2"});
        EXPECT_EQ(r.code, 1);
    }
    rows = csv_rows(read_text(sb.cwd + "/f.csv"));
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[3][0], "0.30000000000000004");
    EXPECT_EQ(mat_doubles(sb.cwd + "/f.mat", "time"), (std::vector<double>{0, 0.2, 0.30000000000000004}));
    expect_mat_equals_csv(sb.cwd + "/f.mat", read_text(sb.cwd + "/f.csv"));
}

TEST(Results, OutputIntervalThatIsNotAMultipleOfTheStepIsRefused) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "out.csv", "--output-interval", "0.25"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "rotorsim-master: usage: --output-interval 0.25: not a whole multiple of the communication step "
                     "0.1\n");
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "out.csv", "--output-interval", "0.05"});
    EXPECT_EQ(r.code, 2);
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "-o", "out.csv", "--output-interval", "0"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
}

// ---- --record / --record-only -------------------------------------------------------------------

std::string header_of(const Sandbox& sb, const std::vector<std::string>& args) {
    auto r = run_master(sb, args);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out.substr(0, r.out.find('\n'));
}

TEST(Results, RecordPatternsSelectColumnsInScenarioThenModelDescriptionOrder) {
    Sandbox sb;
    const std::string fmu = test_fmu("Feedthrough");
    auto run = [&](std::vector<std::string> extra) {
        std::vector<std::string> args{"run", fmu, "--stop", "0.1"};
        args.insert(args.end(), extra.begin(), extra.end());
        return header_of(sb, args);
    };
    EXPECT_EQ(run({}), "time,y,x,m,nb,tag");
    EXPECT_EQ(run({"--record", "t_local"}), "time,y,x,m,nb,tag,t_local");  // an exact name, as before
    // Globs add to the outputs: the extra variables come in modelDescription order (u, k, x0, t_local,
    // n, b, label), whatever the order of the options.
    EXPECT_EQ(run({"--record", "t_*", "--record", "?0", "--record", "[ub]"}), "time,y,x,m,nb,tag,u,x0,t_local,b");
    EXPECT_EQ(run({"--record", "*"}), "time,y,x,m,nb,tag,u,k,x0,t_local,n,b,label");
    // --record-only keeps only what matches: outputs in their order, then the others.
    EXPECT_EQ(run({"--record-only", "x*"}), "time,x,x0");
    EXPECT_EQ(run({"--record-only", "x", "--record", "t_local"}), "time,x,t_local");
    EXPECT_EQ(run({"--record-only", "[!xy]*"}), "time,m,nb,tag,u,k,t_local,n,b,label");
    // A quoted glob character: matches the name literally.
    EXPECT_EQ(run({"--record-only", "t\\_local"}), "time,t_local");

    const std::string ssd = system_ssd(sb);
    auto sys = [&](std::vector<std::string> extra) {
        std::vector<std::string> args{"run", ssd, "--stop", "0.1"};
        args.insert(args.end(), extra.begin(), extra.end());
        return header_of(sb, args);
    };
    EXPECT_EQ(sys({"--record-only", "B.*"}), "time,B.y,B.x,B.m,B.nb,B.tag,B.u,B.k,B.x0,B.t_local,B.n,B.b,B.label");
    EXPECT_EQ(sys({"--record-only", "*.x*"}), "time,A.x,B.x,A.x0,B.x0");
    EXPECT_EQ(sys({"--record-only", "root.*"}), "time,root.out");
    EXPECT_EQ(sys({"--record-only", "*.y", "--record", "A.t_local"}), "time,A.y,B.y,A.t_local");
}

TEST(Results, ARecordPatternMatchingNothingIsRefused) {
    Sandbox sb;
    const std::string fmu = test_fmu("Feedthrough");
    auto r = run_master(sb, {"run", fmu, "--record-only", "x", "--record-only", "heli.*", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "rotorsim-master: " + fmu + ": --record-only heli.*: matches no variable\n");
    r = run_master(sb, {"run", fmu, "--record", "zz", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "rotorsim-master: " + fmu + ": --record zz: no variable \"zz\"\n");
    const std::string ssd = system_ssd(sb);
    r = run_master(sb, {"run", ssd, "--record-only", "C.*", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(": --record-only C.*: matches no variable\n"), std::string::npos) << r.err;
    r = run_master(sb, {"run", ssd, "--record", "C.x", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(": --record C.x: \"C.x\" does not start with a component name followed by '.'\n"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
}

TEST(Results, RecordOnlyAndOutputIntervalShrinkTheResult) {
    // The issue's point: a long run writes only what is asked for. 1000 steps of the two-component
    // system: every column every step, against two columns every 0.1 s.
    Sandbox sb;
    const std::string ssd = system_ssd(sb);
    auto full = run_master(sb, {"run", ssd, "--step", "0.001", "-o", "full.csv"});
    auto small = run_master(sb, {"run", ssd, "--step", "0.001", "-o", "small.csv", "--record-only", "A.x",
                                 "--record-only", "root.out", "--output-interval", "0.1"});
    ASSERT_EQ(full.code, 0) << full.err;
    ASSERT_EQ(small.code, 0) << small.err;
    const auto full_size = fs::file_size(sb.cwd + "/full.csv"), small_size = fs::file_size(sb.cwd + "/small.csv");
    auto rows = csv_rows(read_text(sb.cwd + "/small.csv"));
    ASSERT_EQ(rows.size(), 12u);  // header + t = 0, 0.1, ..., 1
    EXPECT_EQ(rows[0], (std::vector<std::string>{"time", "A.x", "root.out"}));
    EXPECT_EQ(csv_rows(read_text(sb.cwd + "/full.csv")).size(), 1002u);
    std::printf("full: %ju bytes, --record-only A.x root.out --output-interval 0.1: %ju bytes\n",
                static_cast<std::uintmax_t>(full_size), static_cast<std::uintmax_t>(small_size));
    EXPECT_LT(small_size * 200, full_size);
}

}  // namespace
