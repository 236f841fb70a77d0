// The defects an outside test of rotorsim-master found (hostile and unusual input, as a careful
// new user or an attacker would try it), each as a regression test that failed before its fix:
// permission-only zip entries, the run-wide extraction cap, initial values around a cycle, the
// last step of an FMU that ends the simulation, values that nothing should accept, an output
// over an input, and a run that dies inside an FMU (crash, hang, signals).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include <sys/stat.h>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

const char* kSsdHead = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="robustness">
  <ssd:System name="root">
)";
const char* kSsdTail = R"(  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="org.example.rotorsim">
        <rs:Stepping xmlns:rs="urn:example:rotorsim:ssp" stepSize="0.25"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";

std::string component(const std::string& name, const std::string& source, const std::string& connectors = "") {
    return "      <ssd:Component name=\"" + name + "\" source=\"" + source + "\">\n" +
           (connectors.empty() ? "" : "        <ssd:Connectors>\n" + connectors + "        </ssd:Connectors>\n") +
           "      </ssd:Component>\n";
}
std::string connector(const std::string& name, const std::string& kind) {
    return "          <ssd:Connector name=\"" + name + "\" kind=\"" + kind + "\"/>\n";
}

// A.x (= x0 + k t, no feedthrough) feeds B.u; B.y (= B.u, feedthrough) feeds A.u. A cycle of
// components, but no algebraic loop: A.y depends on A.u, A.x does not.
std::string cycle_ssd(bool b_first, const std::string& extra_parameters = "") {
    std::string a = component("A", "resources/Feedthrough.fmu",
                              connector("x", "output") + connector("u", "input") + connector("y", "output"));
    std::string b = component("B", "resources/Feedthrough.fmu", connector("u", "input") + connector("y", "output"));
    return std::string(kSsdHead) + R"(    <ssd:ParameterBindings>
      <ssd:ParameterBinding>
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="system">
            <ssv:Parameters>
              <ssv:Parameter name="A.x0"><ssv:Real value="5"/></ssv:Parameter>
)" + extra_parameters + R"(            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
    <ssd:Elements>
)" + (b_first ? b + a : a + b) +
           R"(    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="x" endElement="B" endConnector="u"/>
      <ssd:Connection startElement="B" startConnector="y" endElement="A" endConnector="u"/>
    </ssd:Connections>
)" + kSsdTail;
}

std::string setup_ssd(const Sandbox& sb, const std::string& ssd) {
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu", fs::copy_options::overwrite_existing);
    write_text(sb.files + "/SystemStructure.ssd", ssd);
    return sb.files + "/SystemStructure.ssd";
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

}  // namespace

// ---- 1. zip entries with permission bits and no file-type bits ----------------------------------

TEST(Robustness, AnFmuWhoseZipEntriesCarryOnlyPermissionBitsRuns) {
    Sandbox sb;
    const std::string fmu = sb.files + "/Perm.fmu";
    // As Python's zipfile.writestr writes them: 0o600 with no S_IFREG, folders 0o700 with no S_IFDIR.
    write_zip(fmu, {{"modelDescription.xml", test_xml("Feedthrough"), false, 0600u},
                    {"binaries/", "", false, 0700u},
                    {"binaries/linux64/", "", false, 0700u},
                    {"binaries/linux64/Feedthrough.so", read_text(test_so("Feedthrough")), false, 0600u},
                    {"resources/placeholder.txt", "", false, 0600u}});
    auto r = run_master(sb, {"run", fmu, "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(csv_rows(read_text(sb.cwd + "/out.csv")).size(), 12u);  // header + 0 .. 1 in 0.1
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

// ---- 2. the extraction cap is the run's, checked before writing -------------------------------

TEST(Robustness, FourComponentsOfOneLargeFmuAreRefusedOverTheRunsExtractionLimit) {
    Sandbox sb;
    // A 3 MiB FMU (a resource of zeros: deflated it is a few KiB), used by four components.
    write_zip(sb.files + "/Big.fmu", {{"modelDescription.xml", test_xml("Feedthrough")},
                                      {"binaries/linux64/Feedthrough.so", read_text(test_so("Feedthrough"))},
                                      {"resources/padding.bin", std::string(3u << 20, '\0')}});
    std::string elements;
    for (const char* n : {"A", "B", "C", "D"}) elements += component(n, "resources/Big.fmu");
    const std::string ssd = std::string(kSsdHead) + "    <ssd:Elements>\n" + elements + "    </ssd:Elements>\n" + kSsdTail;
    write_zip(sb.files + "/four.ssp", {{"SystemStructure.ssd", ssd}, {"resources/Big.fmu", read_text(sb.files + "/Big.fmu")}});

    // Each extraction alone is far below the limit; together they are over it.
    auto r = run_master(sb, {"run", sb.files + "/four.ssp", "--extract-limit", "10MiB", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1) << r.err;
    // The sizes (3.02 MiB, 9.08 MiB in a Release build) depend on the test library's build.
    EXPECT_EQ(r.err.rfind("rotorsim-master: " + sb.files + "/four.ssp: resources/Big.fmu: archive expands to 3", 0), 0u)
        << r.err;
    EXPECT_NE(r.err.find(" MiB already extracted in this run that is more than the run's extraction limit of 10 MiB\n"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(count_lines(r.err), 1u) << r.err;
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_FALSE(fs::exists(sb.cwd + "/out.csv")) << "refused before the result file was created";

    // The same system under a limit it fits runs.
    r = run_master(sb, {"run", sb.files + "/four.ssp", "--extract-limit", "16M", "-o", "out.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Robustness, ABadExtractionLimitIsAUsageError) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--extract-limit", "lots"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--extract-limit lots: not a size"), std::string::npos) << r.err;
}

// ---- 3. initial values around a cycle of components -----------------------------------------

TEST(Robustness, ACycleWithoutAnAlgebraicLoopStartsFromTheInitialOutputsInEitherOrder) {
    for (bool b_first : {false, true}) {
        SCOPED_TRACE(b_first ? "B declared first" : "A declared first");
        Sandbox sb;
        auto r = run_master(sb, {"run", setup_ssd(sb, cycle_ssd(b_first)), "-o", "out.csv"});
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(r.err.find("algebraic loop"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("did not settle"), std::string::npos) << r.err;
        auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
        ASSERT_GE(rows.size(), 2u);
        // At t = 0: A.x = x0 = 5, so B.u = B.y = 5 and A.u = A.y = 5, whatever the order.
        EXPECT_EQ(rows[1][column(rows[0], "A.x")], "5");
        EXPECT_EQ(rows[1][column(rows[0], "B.y")], "5");
        EXPECT_EQ(rows[1][column(rows[0], "A.y")], "5");
    }
}

// ---- 5. the last step of an FMU that ends the simulation ------------------------------------

TEST(Robustness, AnFmuThatEndsTheSimulationAtTheEndOfAStepKeepsThatStepsRow) {
    Sandbox sb;
    // Stairs with stop_at on a communication point ends with fmi2Discard + fmi2Terminated and
    // fmi2LastSuccessfulTime = t + h, as the Reference FMU Stair does at t = 9.
    auto r = run_master(sb, {"run", test_fmu("Stairs"), "--set", "stop_at=0.5", "-o", "out.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("instance \"Stairs\" ended the simulation at t=0.5 (fmi2Discard with fmi2Terminated); "
                         "last row at t=0.5"),
              std::string::npos)
        << r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(rows.size(), 7u);  // header + 0 .. 0.5
    EXPECT_EQ(rows.back()[0], "0.5");
}

// ---- 6. smaller ones --------------------------------------------------------------------------

TEST(Robustness, AnInputGivenAValueIsNotReportedAsUnconnected) {
    Sandbox sb;
    const std::string ssd = setup_ssd(sb, cycle_ssd(false, R"(              <ssv:Parameter name="B.n"><ssv:Integer value="4"/></ssv:Parameter>
)"));
    auto r = run_master(sb, {"run", ssd, "--set", "A.n=1", "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.find("input A.n is not connected"), std::string::npos) << "set by --set\n" << r.err;
    EXPECT_EQ(r.err.find("input B.n is not connected"), std::string::npos) << "set by the parameter set\n" << r.err;
    EXPECT_NE(r.err.find("input A.b is not connected; it keeps its start value false"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("input B.b is not connected"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("input A.u is not connected"), std::string::npos) << "connected\n" << r.err;
}

TEST(Robustness, NonFiniteValuesAreRefused) {
    for (const char* v : {"NaN", "INF", "-INF"}) {
        Sandbox sb;
        auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--set", std::string("x0=") + v, "-o", "out.csv"});
        EXPECT_EQ(r.code, 1) << r.err;
        EXPECT_NE(r.err.find(std::string("--set x0=") + v + ": "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("is not a finite number"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(sb.cwd + "/out.csv"));
    }
    Sandbox sb;
    const std::string ssd = setup_ssd(sb, cycle_ssd(false, R"(              <ssv:Parameter name="B.k"><ssv:Real value="NaN"/></ssv:Parameter>
)"));
    auto r = run_master(sb, {"run", ssd, "-o", "out.csv"});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("Parameter \"B.k\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("B.k: nan is not a finite number"), std::string::npos) << r.err;
}

TEST(Robustness, AnOutputNamingAnInputOfTheRunIsRefusedAndTheInputKept) {
    Sandbox sb;
    const std::string fmu = sb.files + "/F.fmu";
    fs::copy_file(test_fmu("Feedthrough"), fmu);
    const std::string before = read_text(fmu);
    for (const std::string& out : {fmu, sb.files + "/../files/./F.fmu"}) {
        auto r = run_master(sb, {"run", fmu, "-o", out});
        EXPECT_EQ(r.code, 1) << r.err;
        EXPECT_NE(r.err.find("--output " + out + ": is "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("an input of this run; refusing to overwrite it"), std::string::npos) << r.err;
        EXPECT_EQ(read_text(fmu), before);
    }
    // An .ssd's own file, its FMUs and its parameter files are inputs too, and so is --expect's.
    const std::string ssd = setup_ssd(sb, cycle_ssd(false));
    for (const std::string& out : {ssd, sb.files + "/resources/Feedthrough.fmu"}) {
        const std::string kept = read_text(out);
        auto r = run_master(sb, {"run", ssd, "-o", out});
        EXPECT_EQ(r.code, 1) << r.err;
        EXPECT_NE(r.err.find("an input of this run"), std::string::npos) << r.err;
        EXPECT_EQ(read_text(out), kept);
    }
    write_text(sb.files + "/ref.csv", "time\n0\n");
    auto r = run_master(sb, {"run", fmu, "-o", sb.files + "/ref.csv", "--expect", sb.files + "/ref.csv"});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(read_text(sb.files + "/ref.csv"), "time\n0\n");
}

// ---- 4. a run that dies inside an FMU ---------------------------------------------------------
// The Crashing and Hanging test FMUs output y = t and crash (null pointer) or loop forever in the
// first fmi2DoStep that would pass crash_at / hang_at (0.5 by default), with steps of 0.1.

namespace {

using Clock = std::chrono::steady_clock;

// Waits until `path` holds `lines` lines (the master has written that many rows).
bool wait_for_lines(const std::string& path, std::size_t lines, double seconds) {
    auto until = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < until) {
        if (fs::exists(path) && count_lines(read_text(path)) >= lines) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

// Every completed row up to the one before the failing step, each complete: 0, 0.1, .. 0.5.
void expect_whole_rows_up_to_half(const std::string& csv) {
    auto rows = csv_rows(csv);
    ASSERT_EQ(rows.size(), 7u) << csv;
    EXPECT_EQ(rows.back().size(), rows.front().size());
    EXPECT_EQ(rows.back()[0], "0.5");
    EXPECT_EQ(csv.back(), '\n') << "no row cut in half";
}

}  // namespace

TEST(Robustness, ACrashInsideAnFmuLeavesEveryCompletedRowAndNoTemporaryFolder) {
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Crashing"), "--stop", "1", "--step", "0.1", "-o", "out.csv"});
    EXPECT_NE(r.code, 0) << r.err;
    expect_whole_rows_up_to_half(read_text(sb.cwd + "/out.csv"));
    EXPECT_TRUE(becomes_empty(sb.tmp, 2.0)) << "the clean-up process removes the folder of a crashed run";
}

TEST(Robustness, SigkillLeavesNoTemporaryFolder) {
    Sandbox sb;
    int pid = start_master(sb, {"run", test_fmu("Hanging"), "--stop", "1", "--step", "0.1", "-o", "out.csv"});
    ASSERT_TRUE(wait_for_lines(sb.cwd + "/out.csv", 7, 10.0));
    kill(pid, SIGKILL);
    auto r = wait_master(sb, pid);
    EXPECT_EQ(r.code, 128 + SIGKILL);
    expect_whole_rows_up_to_half(read_text(sb.cwd + "/out.csv"));
    EXPECT_TRUE(becomes_empty(sb.tmp, 2.0));
}

TEST(Robustness, SigtermEndsARunStuckInsideAnFmuCallWithinTheGrace) {
    Sandbox sb;
    int pid = start_master(sb, {"run", test_fmu("Hanging"), "--stop", "1", "--step", "0.1", "-o", "out.csv"});
    ASSERT_TRUE(wait_for_lines(sb.cwd + "/out.csv", 7, 10.0));
    auto t0 = Clock::now();
    kill(pid, SIGTERM);
    auto r = wait_master(sb, pid);
    double took = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_EQ(r.code, 128 + SIGTERM) << r.err;
    EXPECT_LT(took, 3.0) << "2 s of grace, then the master ends itself";
    EXPECT_GT(took, 1.5);
    EXPECT_NE(r.err.find("rotorsim-master: " + test_fmu("Hanging") + ": interrupted by SIGTERM inside " +
                         test_fmu("Hanging") + ": instance \"Hanging\": fmi2DoStep(t=0.5, h="),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("which did not stop within 2 s; ended there\n"), std::string::npos) << r.err;
    expect_whole_rows_up_to_half(read_text(sb.cwd + "/out.csv"));
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty()) << "removed before the master ended";
}

TEST(Robustness, TheStepTimeoutEndsAnInProcessRunWithTheCallNamed) {
    Sandbox sb;
    auto t0 = Clock::now();
    auto r = run_master(sb, {"run", test_fmu("Hanging"), "--stop", "1", "--step", "0.1", "--step-timeout", "1", "-o",
                             "out.csv"});
    double took = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_LT(took, 1.0 + 1.0);
    EXPECT_EQ(count_lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("rotorsim-master: " + test_fmu("Hanging") + ": instance \"Hanging\": fmi2DoStep(t=0.5, h="),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("did not return within 1 s (--step-timeout)"), std::string::npos) << r.err;
    expect_whole_rows_up_to_half(read_text(sb.cwd + "/out.csv"));
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}
