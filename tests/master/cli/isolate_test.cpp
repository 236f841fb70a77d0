// --isolate and --step-timeout, end to end through the built binary: an FMU that crashes or
// hangs ends the run with one line naming the FMU, the call and the time, within the timeout,
// keeping every completed row and leaving no temporary folder and no worker process behind;
// an FMU that behaves gives byte for byte the same results as in-process.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Processes that carry this sandbox's TMPDIR (the master, its workers and its clean-up process
// do), but the clean-up process ("rotorsim-janitor", which outlives a killed master for as long as
// it takes to remove the folder): after the master has ended, any such process is a leftover worker.
std::vector<int> sandbox_processes(const Sandbox& sb) {
    const std::string marker = "TMPDIR=" + sb.tmp;
    std::vector<int> pids;
    for (const auto& e : fs::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
        std::string comm;
        std::getline(std::ifstream(e.path() / "comm"), comm);
        if (comm == "rotorsim-janitor") continue;
        std::ifstream env(e.path() / "environ", std::ios::binary);
        std::string var;
        while (std::getline(env, var, '\0'))
            if (var == marker) {
                pids.push_back(std::stoi(name));
                break;
            }
    }
    return pids;
}

struct Timed {
    RunOutput r;
    double seconds = 0;
};

// Starts the master without waiting for it (run_master waits); stdout/stderr to files.
pid_t spawn_master(const Sandbox& sb, const std::vector<std::string>& args) {
    pid_t pid = fork();
    if (pid == 0) {
        if (chdir(sb.cwd.c_str()) != 0) _exit(126);
        setenv("TMPDIR", sb.tmp.c_str(), 1);
        int o = open((sb.root + "/stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        int e = open((sb.root + "/stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        dup2(o, 1);
        dup2(e, 2);
        std::vector<std::string> copy = args;
        std::string exe = ROTORSIM_MASTER_EXE;
        std::vector<char*> argv{exe.data()};
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

// Waits for the master, killing it after `limit` seconds so a regression fails instead of
// hanging the test run; -1 if it had to be killed.
int wait_bounded(pid_t pid, double limit) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(limit);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (Clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs the master like run_master, timed, and killed (code -1) after 10 s.
Timed timed_run(const Sandbox& sb, const std::vector<std::string>& args) {
    auto t0 = Clock::now();
    Timed t;
    t.r.code = wait_bounded(spawn_master(sb, args), 10.0);
    t.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    t.r.out = read_text(sb.root + "/stdout.txt");
    t.r.err = read_text(sb.root + "/stderr.txt");
    return t;
}

// The master's error: exactly one line from it, and the last. Without sanitizers it is all of
// stderr but for warnings about the scenario; under ASan the dying worker's report comes first.
std::string master_line(const std::string& err) {
    std::size_t count = 0, others = 0;
    std::string line, last;
    std::istringstream in(err);
    while (std::getline(in, line)) {
        if (line.rfind("rotorsim-master: warning: ", 0) == 0) continue;
        ++others;
        if (line.rfind("rotorsim-master: ", 0) == 0) ++count;
    }
    if (!err.empty() && err.back() == '\n') {
        std::size_t start = err.rfind('\n', err.size() - 2);
        last = err.substr(start == std::string::npos ? 0 : start + 1);
    }
    EXPECT_EQ(count, 1u) << err;
#if !ROTORSIM_SANITIZED  // (not __SANITIZE_ADDRESS__: gcc defines it, clang does not)
    EXPECT_EQ(others, 1u) << err;
#endif
    return last;
}

// Rows 0, 0.1, ..., 0.5 of y = t: everything before the step from t = 0.5 that misbehaves.
void expect_rows_up_to_half(const std::string& csv) {
    auto rows = csv_rows(csv);
    ASSERT_EQ(rows.size(), 7u) << csv;  // header + 6 rows
    EXPECT_EQ(rows[0], (std::vector<std::string>{"time", "y"}));
    for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 2u) << csv;
        double t = 0.1 * static_cast<double>(i - 1);
        EXPECT_NEAR(std::stod(rows[i][0]), t, 1e-12) << csv;
        EXPECT_NEAR(std::stod(rows[i][1]), t, 1e-12) << csv;  // y = t
    }
}

// The contract of a run ended by a misbehaving FMU: exit 1, exactly one line on stderr, naming
// the FMU, the instance and the call with its time, within the timeout + 1 s; rows kept;
// nothing left in TMPDIR, no process left.
void expect_contained(const Sandbox& sb, const Timed& t, const std::string& fmu, const std::string& what) {
    EXPECT_EQ(t.r.code, 1) << t.r.err;
    const std::string line = master_line(t.r.err);
    const std::string head = "rotorsim-master: " + test_fmu(fmu) + ": instance \"" + fmu + "\": fmi2DoStep(t=0.5, h=";
    EXPECT_EQ(line.rfind(head, 0), 0u) << "expected " << head << "\n got: " << t.r.err;
    EXPECT_NE(line.find(what), std::string::npos) << "expected: " << what << "\n got: " << t.r.err;
    EXPECT_LT(t.seconds, 2.0 + 1.0) << "with --step-timeout 2";
    expect_rows_up_to_half(read_text(sb.cwd + "/out.csv"));
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty()) << "left in TMPDIR";
    EXPECT_TRUE(sandbox_processes(sb).empty()) << "worker process left";
}

TEST(Isolate, CrashingFmuEndsTheRunWithOneLineAndKeepsEveryRow) {
    Sandbox sb;
    Timed t = timed_run(sb, {"run", test_fmu("Crashing"), "--isolate", "--step-timeout", "2", "-o", "out.csv"});
    // SIGSEGV normally, SIGABRT or an exit status under ASan: assert on the death, not the signal.
    expect_contained(sb, t, "Crashing", "the worker process died (");
}

TEST(Isolate, HangingFmuIsKilledAfterTheStepTimeout) {
    Sandbox sb;
    Timed t = timed_run(sb, {"run", test_fmu("Hanging"), "--isolate", "--step-timeout", "2", "-o", "out.csv"});
    expect_contained(sb, t, "Hanging", "did not return within 2 s (--step-timeout)");
    EXPECT_GE(t.seconds, 2.0) << "killed before the timeout";
}

TEST(Isolate, CrashAtAnotherTimeIsReportedAtThatStep) {
    // crash_at reaches the worker through fmi2SetReal before initialization.
    Sandbox sb;
    auto r = run_master(sb, {"run", test_fmu("Crashing"), "--isolate", "--set", "crash_at=0.2", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("instance \"Crashing\": fmi2DoStep(t=0.2, h="), std::string::npos) << r.err;
    EXPECT_EQ(csv_rows(read_text(sb.cwd + "/out.csv")).size(), 4u);  // header + 0, 0.1, 0.2
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Isolate, FeedthroughGivesByteForByteTheSameCsvAsInProcess) {
    Sandbox sb;
    const std::vector<std::string> args{"run", test_fmu("Feedthrough"), "--set", "k=2", "--set", "x0=1", "--set",
                                        "u=3.5", "--set", "n=4", "--set", "b=true", "--set", "label=a,\"b\" c",
                                        "--record", "t_local", "--step", "0.01"};
    auto in = args, iso = args;
    in.insert(in.end(), {"-o", "in.csv"});
    iso.insert(iso.end(), {"-o", "iso.csv", "--isolate", "--step-timeout", "10"});
    auto a = run_master(sb, in);
    auto b = run_master(sb, iso);
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    const std::string csv = read_text(sb.cwd + "/in.csv");
    EXPECT_EQ(csv_rows(csv).size(), 102u);
    EXPECT_NE(csv.find("\"a,\"\"b\"\" c@4\""), std::string::npos) << csv;  // String, Integer through the worker
    EXPECT_EQ(read_text(sb.cwd + "/iso.csv"), csv);
    EXPECT_EQ(b.err, a.err);
    // And to stdout: the worker must not write there, nor keep it open.
    auto c = run_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.2", "--isolate"});
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_EQ(c.out, "time,y,x,m,nb,tag\n0,0,0,0,1,\"hello@0\"\n0.1,0,0.1,0,1,\"hello@0\"\n0.2,0,0.2,0,1,\"hello@0\"\n");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(sandbox_processes(sb).empty());
}

// Two Feedthrough components, A driving B with one signal of each type.
const char* kTwoComponents = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="pair">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="A" source="resources/Feedthrough.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="y" kind="output"/>
          <ssd:Connector name="x" kind="output"/>
          <ssd:Connector name="m" kind="output"/>
          <ssd:Connector name="nb" kind="output"/>
          <ssd:Connector name="tag" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B" source="resources/Feedthrough.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="n" kind="input"/>
          <ssd:Connector name="b" kind="input"/>
          <ssd:Connector name="y" kind="output"/>
          <ssd:Connector name="m" kind="output"/>
          <ssd:Connector name="nb" kind="output"/>
          <ssd:Connector name="tag" kind="output"/>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="x" endElement="B" endConnector="u"/>
      <ssd:Connection startElement="A" startConnector="m" endElement="B" endConnector="n"/>
      <ssd:Connection startElement="A" startConnector="nb" endElement="B" endConnector="b"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
)";

TEST(Isolate, SspSystemOfTwoComponentsGivesByteForByteTheSameCsv) {
    Sandbox sb;
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu");
    const std::string ssd = sb.files + "/SystemStructure.ssd";
    write_text(ssd, kTwoComponents);
    for (const char* algorithm : {"gauss-seidel", "jacobi"}) {
        const std::vector<std::string> args{"run", ssd, "--step", "0.125", "--algorithm", algorithm, "--set",
                                            "A.n=7", "--set", "A.label=left", "--set", "B.label=right, \"quoted\"",
                                            "--set", "A.k=3"};
        auto in = args, iso = args;
        in.insert(in.end(), {"-o", "in.csv"});
        iso.insert(iso.end(), {"-o", "iso.csv", "--isolate"});
        auto a = run_master(sb, in);
        auto b = run_master(sb, iso);
        ASSERT_EQ(a.code, 0) << a.err;
        ASSERT_EQ(b.code, 0) << b.err;
        const std::string csv = read_text(sb.cwd + "/in.csv");
        EXPECT_EQ(csv.substr(0, csv.find('\n')), "time,A.y,A.x,A.m,A.nb,A.tag,B.y,B.x,B.m,B.nb,B.tag") << csv;
        // A: m = 2 n, nb = !b (b unset); B gets them over Integer/Boolean links, its own String.
        EXPECT_NE(csv.find(",14,1,\"left@7\","), std::string::npos) << csv;
        EXPECT_NE(csv.find(",28,0,\"right, \"\"quoted\"\"@14\"\n"), std::string::npos) << csv;
        EXPECT_EQ(csv_rows(csv).size(), 10u);
        EXPECT_EQ(read_text(sb.cwd + "/iso.csv"), csv) << algorithm;
        EXPECT_EQ(b.err, a.err) << algorithm;
    }
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Isolate, CrashOfOneComponentEndsTheOthersWorkerCleanly) {
    // B's crash unwinds the run: A, still healthy, gets fmi2Terminate and fmi2FreeInstance and
    // its worker is reaped too.
    Sandbox sb;
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu");
    fs::copy_file(test_fmu("Crashing"), sb.files + "/resources/Crashing.fmu");
    const std::string ssd = sb.files + "/SystemStructure.ssd";
    write_text(ssd, replace(replace(kTwoComponents, R"(<ssd:Component name="B" source="resources/Feedthrough.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"/>
          <ssd:Connector name="n" kind="input"/>
          <ssd:Connector name="b" kind="input"/>
          <ssd:Connector name="y" kind="output"/>
          <ssd:Connector name="m" kind="output"/>
          <ssd:Connector name="nb" kind="output"/>
          <ssd:Connector name="tag" kind="output"/>
        </ssd:Connectors>)",
                                        R"(<ssd:Component name="B" source="resources/Crashing.fmu">)"),
                            R"(<ssd:Connections>
      <ssd:Connection startElement="A" startConnector="x" endElement="B" endConnector="u"/>
      <ssd:Connection startElement="A" startConnector="m" endElement="B" endConnector="n"/>
      <ssd:Connection startElement="A" startConnector="nb" endElement="B" endConnector="b"/>
    </ssd:Connections>)",
                            ""));
    Timed t = timed_run(sb, {"run", ssd, "--step", "0.1", "--isolate", "--step-timeout", "2", "-o", "out.csv"});
    EXPECT_EQ(t.r.code, 1) << t.r.err;
    const std::string line = master_line(t.r.err);
    EXPECT_EQ(line.rfind("rotorsim-master: " + sb.files + "/resources/Crashing.fmu: instance \"B\": fmi2DoStep(t=0.5, h=", 0),
              0u)
        << t.r.err;
    EXPECT_NE(line.find("the worker process died ("), std::string::npos) << t.r.err;
    auto rows = csv_rows(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(rows.size(), 7u);
    EXPECT_EQ(rows[0].back(), "B.y");
    EXPECT_NEAR(std::stod(rows.back().back()), 0.5, 1e-12);
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(sandbox_processes(sb).empty()) << "worker process left";
}

TEST(Isolate, FmuStatusesAreReportedInTheSameWordsAsInProcess) {
    // Discard + Terminated (fmi2GetBooleanStatus/GetRealStatus through the worker) and fmi2Error,
    // with the FMU's own log lines, which the worker prints to the inherited stderr.
    Sandbox sb;
    for (const char* fmu : {"Stairs", "Failing"}) {
        auto a = run_master(sb, {"run", test_fmu(fmu), "-o", "in.csv"});
        auto b = run_master(sb, {"run", test_fmu(fmu), "-o", "iso.csv", "--isolate"});
        EXPECT_EQ(b.code, a.code) << fmu;
        EXPECT_FALSE(a.err.empty()) << fmu;
        EXPECT_EQ(b.err, a.err) << fmu;
        EXPECT_EQ(read_text(sb.cwd + "/iso.csv"), read_text(sb.cwd + "/in.csv")) << fmu;
    }
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Isolate, LibraryRefusedByTheWorkerGivesTheLoaderMessage) {
    // The worker runs the same loader (dlopen, 34 symbols, version checks) as in-process.
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", test_xml("Feedthrough"), "NoCancelStep", "Feedthrough");
    auto a = run_master(sb, {"run", sb.files + "/a.fmu"});
    auto b = run_master(sb, {"run", sb.files + "/a.fmu", "--isolate"});
    EXPECT_EQ(b.code, 1);
    EXPECT_EQ(b.err, a.err);
    EXPECT_EQ(b.err, "rotorsim-master: " + sb.files +
                         "/a.fmu: binaries/linux64/Feedthrough.so: missing function fmi2CancelStep (an FMI 2.0 "
                         "co-simulation FMU must export all 34)\n");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(sandbox_processes(sb).empty());
}

TEST(Isolate, CrashInTheLibrarysStaticInitializerIsContained) {
    // The master must not dlopen the library itself: only the worker runs its code.
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", test_xml("Feedthrough"), "CrashOnLoad", "Feedthrough");
    Timed t = timed_run(sb, {"run", sb.files + "/a.fmu", "--isolate", "-o", "out.csv"});
    EXPECT_EQ(t.r.code, 1) << t.r.err;
    EXPECT_EQ(master_line(t.r.err).rfind("rotorsim-master: " + sb.files + "/a.fmu: instance \"Feedthrough\": loading "
                            "binaries/linux64/Feedthrough.so: the worker process died (",
                            0),
              0u)
        << t.r.err;
    EXPECT_EQ(read_text(sb.cwd + "/out.csv"), "time,y,x,m,nb,tag\n");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(sandbox_processes(sb).empty());
}

TEST(Isolate, StepTimeoutParsesWithoutIsolateAndRefusesNonPositiveValues) {
    Sandbox sb;
    // Without --isolate the option is accepted (in-process it ends the master when a call outlives
    // it: Robustness.TheStepTimeoutEndsAnInProcessRunWithTheCallNamed).
    auto ok = run_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "0.1", "--step-timeout", "0.5", "-o", "o.csv"});
    EXPECT_EQ(ok.code, 0) << ok.err;
    for (const char* bad : {"0", "-1", "soon"}) {
        auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--isolate", "--step-timeout", bad});
        EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
        EXPECT_NE(r.err.find("--step-timeout"), std::string::npos) << r.err;
    }
}

// Waits (up to 10 s) until the master and its worker both run.
bool wait_for_worker(const Sandbox& sb) {
    for (int i = 0; i < 1000; ++i) {
        if (sandbox_processes(sb).size() >= 2) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

TEST(Isolate, SigtermDuringAHangingCallEndsTheRunCleanly) {
    // No --step-timeout: only the interrupt can end the wait for the hanging worker.
    Sandbox sb;
    pid_t pid = spawn_master(sb, {"run", test_fmu("Hanging"), "--isolate", "-o", "out.csv"});
    ASSERT_TRUE(wait_for_worker(sb));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the hanging fmi2DoStep
    kill(pid, SIGTERM);
    EXPECT_EQ(wait_bounded(pid, 10.0), 1) << "-1: still running 10 s after SIGTERM";
    const std::string err = read_text(sb.root + "/stderr.txt");
    EXPECT_NE(err.find("instance \"Hanging\": fmi2DoStep(t=0.5, h="), std::string::npos) << err;
    EXPECT_NE(err.find("interrupted"), std::string::npos) << err;
    expect_rows_up_to_half(read_text(sb.cwd + "/out.csv"));
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(sandbox_processes(sb).empty());
}

TEST(Isolate, WorkerDiesWithAMasterKilledOutright) {
    // SIGKILL leaves the master no chance to clean up: the worker must still not outlive it.
    Sandbox sb;
    pid_t pid = spawn_master(sb, {"run", test_fmu("Hanging"), "--isolate", "-o", "out.csv"});
    ASSERT_TRUE(wait_for_worker(sb));
    kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    bool gone = false;
    for (int i = 0; i < 200 && !gone; ++i) {
        gone = sandbox_processes(sb).empty();
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "worker outlived the master";
}

}  // namespace
