// The stepping algorithms on systems of the Gain (y = a*u + b + bt*t, direct feedthrough) and
// Lag (exact first-order lag or integrator) test FMUs: multirate against closed forms,
// algebraic loops against their analytic fixed point, and the variable communication step on a
// stiff pair against a fine fixed-step reference run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

struct Part {
    std::string name, fmu;  // fmu: "Gain" or "Lag" (or a file under resources/ without .fmu)
    std::string output;     // "y" or "x"
};

// An SSD of components with an input u and one output each, connected as `links`
// ({"A.y", "B.u"}, ...).
std::string system_ssd(const std::vector<Part>& parts, const std::vector<std::pair<std::string, std::string>>& links,
                       double stop) {
    std::string s = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="stepping">
  <ssd:System name="root">
    <ssd:Elements>
)";
    for (const auto& p : parts)
        s += "      <ssd:Component name=\"" + p.name + "\" source=\"resources/" + p.fmu +
             ".fmu\">\n        <ssd:Connectors>\n          <ssd:Connector name=\"u\" kind=\"input\"/><ssd:Connector name=\"" +
             p.output + "\" kind=\"output\"/>\n        </ssd:Connectors>\n      </ssd:Component>\n";
    s += "    </ssd:Elements>\n    <ssd:Connections>\n";
    auto split = [](const std::string& v) { return std::make_pair(v.substr(0, v.find('.')), v.substr(v.find('.') + 1)); };
    for (const auto& [from, to] : links) {
        auto [fe, fc] = split(from);
        auto [te, tc] = split(to);
        s += "      <ssd:Connection startElement=\"" + fe + "\" startConnector=\"" + fc + "\" endElement=\"" + te +
             "\" endConnector=\"" + tc + "\"/>\n";
    }
    s += "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"" +
         std::to_string(stop) + "\"/>\n</ssd:SystemStructureDescription>\n";
    return s;
}

std::string setup_gain_lag_feedthrough(const Sandbox& sb, const std::string& ssd) {
    fs::create_directories(sb.files + "/resources");
    for (const char* f : {"Gain", "Lag", "Feedthrough"})
        fs::copy_file(test_fmu(f), sb.files + "/resources/" + f + ".fmu", fs::copy_options::overwrite_existing);
    write_text(sb.files + "/system.ssd", ssd);
    return sb.files + "/system.ssd";
}

struct ResultTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::size_t col(const std::string& n) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == n) return i;
        ADD_FAILURE() << "no column " << n;
        return 0;
    }
    double at(std::size_t row, const std::string& n) const { return rows.at(row).at(col(n)); }
};

ResultTable result_table(const std::string& path) {
    auto r = csv_rows(read_text(path));
    ResultTable t;
    t.header = r.at(0);
    for (std::size_t i = 1; i < r.size(); ++i) {
        std::vector<double> row;
        for (const auto& f : r[i]) row.push_back(std::stod(f));
        t.rows.push_back(row);
    }
    return t;
}

// ---- multirate ---------------------------------------------------------------------------
// S (every 5 base steps) integrates 1: S.x = t at its points. F (base step 0.01) integrates
// S.x as it sees it. G (every 5 base steps) integrates F.x sampled at its step starts.
const std::vector<std::string> kIntegrators = {"--set", "S.tau=0", "--set", "S.k=0", "--set", "S.c=1",
                                               "--set", "F.tau=0", "--set", "G.tau=0", "--step", "0.01",
                                               "--rate", "S=5", "--rate", "G=5", "--no-progress"};

std::string multirate_system(const Sandbox& sb) {
    return setup_gain_lag_feedthrough(sb, system_ssd({{"S", "Lag", "x"}, {"F", "Lag", "x"}, {"G", "Lag", "x"}},
                                {{"S.x", "F.u"}, {"F.x", "G.u"}}, 0.5));
}

TEST(Multirate, HeldOutputsAndSampledInputsGiveTheClosedForm) {
    Sandbox sb;
    auto ssd = multirate_system(sb);
    auto r = run_master(sb, with({"run", ssd, "-o", "mr.csv"}, kIntegrators));
    ASSERT_EQ(r.code, 0) << r.err;
    ResultTable t = result_table(sb.cwd + "/mr.csv");
    ASSERT_EQ(t.rows.size(), 51u);  // rows on the base grid
    const double h = 0.01, H = 0.05;
    std::vector<double> f_at(51);   // F.x at t_j
    for (std::size_t j = 0; j <= 50; ++j) {
        // S is seen held at its last point: 0.05 * floor(k/5) during base step k, so with
        // j = 5q + r: F.x(t_j) = h * H * (5 q (q - 1) / 2 + r q).
        const double q = std::floor(static_cast<double>(j) / 5), rr = static_cast<double>(j % 5);
        f_at[j] = h * H * (5 * q * (q - 1) / 2 + rr * q);
        double g = 0;  // G.x at its last point: the sum of H * F.x at its step starts
        for (std::size_t l = 0; l < static_cast<std::size_t>(q); ++l) g += H * f_at[5 * l];
        SCOPED_TRACE("row " + std::to_string(j));
        EXPECT_NEAR(t.at(j, "time"), h * static_cast<double>(j), 1e-12);
        EXPECT_NEAR(t.at(j, "S.x"), H * q, 1e-12);
        EXPECT_NEAR(t.at(j, "F.x"), f_at[j], 1e-12);
        EXPECT_NEAR(t.at(j, "G.x"), g, 1e-12);
    }
    EXPECT_GT(t.at(50, "G.x"), 1e-4);  // the closed forms are not all zero
}

TEST(Multirate, ExtrapolatedOutputsGiveTheClosedForm) {
    Sandbox sb;
    auto ssd = multirate_system(sb);
    auto r = run_master(sb, with({"run", ssd, "-o", "mr.csv", "--extrapolate"}, kIntegrators));
    ASSERT_EQ(r.code, 0) << r.err;
    ResultTable t = result_table(sb.cwd + "/mr.csv");
    ASSERT_EQ(t.rows.size(), 51u);
    const double h = 0.01, H = 0.05;
    // S.x = t is linear: extrapolated from its last two points it is exact, from t = 0.05 on
    // (before that it has one point and is held at 0). F.x(t_j) = h * sum_{5 <= k < j} h k.
    std::vector<double> f_at(51, 0.0), g_pts;
    for (std::size_t j = 1; j <= 50; ++j) f_at[j] = f_at[j - 1] + (j - 1 >= 5 ? h * h * static_cast<double>(j - 1) : 0.0);
    g_pts.push_back(0);
    for (std::size_t m = 1; m <= 10; ++m) g_pts.push_back(g_pts.back() + H * f_at[5 * (m - 1)]);
    for (std::size_t j = 0; j <= 50; ++j) {
        SCOPED_TRACE("row " + std::to_string(j));
        const std::size_t m = j / 5;
        const double w = static_cast<double>(j % 5) / 5;
        EXPECT_NEAR(t.at(j, "S.x"), j < 5 ? 0.0 : h * static_cast<double>(j), 1e-12);
        EXPECT_NEAR(t.at(j, "F.x"), f_at[j], 1e-12);
        // G between its points: extrapolated from its last two (held while it has one).
        double g = m == 0 ? 0.0 : g_pts[m] + (g_pts[m] - g_pts[m - 1]) * w;
        EXPECT_NEAR(t.at(j, "G.x"), g, 1e-12);
    }
}

TEST(Multirate, BadRatesAreRefused) {
    Sandbox sb;
    auto ssd = multirate_system(sb);
    auto r = run_master(sb, {"run", ssd, "--step", "0.01", "--rate", "X=5", "-o", "a.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("--rate X=5: no component named \"X\" (components: S, F, G)"), std::string::npos) << r.err;
    r = run_master(sb, {"run", ssd, "--step", "0.01", "--rate", "S=7", "-o", "b.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("--rate S=7: the run has 50 base steps, not a whole number of S's steps"), std::string::npos)
        << r.err;
    for (const char* bad : {"S=0", "S=1.5", "S", "=3"}) {
        r = run_master(sb, {"run", ssd, "--step", "0.01", "--rate", bad, "-o", "c.csv"});
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_NE(r.err.find("rotorsim-master: usage: --rate"), std::string::npos) << r.err;
    }
    r = run_master(sb, {"run", ssd, "--step", "0.01", "--rate", "S=5", "--variable-step", "-o", "d.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("multirate stepping needs the fixed base step"), std::string::npos) << r.err;
}

// ---- algebraic loops ---------------------------------------------------------------------
// A.y = a*A.u + b + bt*t, B.y = c*B.u + d + dt*t, B.u = A.y, A.u = B.y.
struct Gains {
    double a, b, bt, c, d, dt;
    std::vector<std::string> sets() const {
        auto v = [](double x) { return std::to_string(x); };
        return {"--set", "A.a=" + v(a), "--set", "A.b=" + v(b), "--set", "A.bt=" + v(bt),
                "--set", "B.a=" + v(c), "--set", "B.b=" + v(d), "--set", "B.bt=" + v(dt)};
    }
    double y1(double t) const { return (a * (d + dt * t) + b + bt * t) / (1 - a * c); }
    double y2(double t) const { return c * y1(t) + d + dt * t; }
};
const Gains kGains{0.5, 1, 2, -0.8, -1, 1};

std::string loop_system(const Sandbox& sb, const std::string& fmu = "Gain") {
    return setup_gain_lag_feedthrough(sb, system_ssd({{"A", fmu, "y"}, {"B", fmu, "y"}}, {{"A.y", "B.u"}, {"B.y", "A.u"}}, 1));
}

void expect_at_fixed_point(const ResultTable& t, const Gains& g) {
    ASSERT_EQ(t.rows.size(), 11u);
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const double time = t.at(i, "time");
        SCOPED_TRACE("t=" + std::to_string(time));
        EXPECT_NEAR(t.at(i, "A.y"), g.y1(time), 1e-10);
        EXPECT_NEAR(t.at(i, "B.y"), g.y2(time), 1e-10);
        EXPECT_NEAR(t.at(i, "A.u"), g.y2(time), 1e-10);  // the inputs held over the step ending here
        EXPECT_NEAR(t.at(i, "B.u"), g.y1(time), 1e-10);
    }
}

TEST(Loops, IteratedLoopIsAtTheFixedPointAtInitializationAndEveryStep) {
    Sandbox sb;
    auto ssd = loop_system(sb);
    const std::vector<std::vector<std::string>> variants = {
        {},
        // The tolerance bounds the residual G(u) - u; the error is up to |(I - dG/du)^-1| (1.3
        // here) times that, so the fixed point, which stops just under it, is asked for 1e-12.
        {"--loop-solver", "fixed-point", "--loop-tolerance", "1e-12"},
        {"--loop-solver", "fixed-point", "--relaxation", "0.7", "--loop-tolerance", "1e-12"},
        {"--algorithm", "jacobi"},
        {"--isolate"},  // FMU state travels over the worker protocol
    };
    std::string first_csv;
    for (const auto& v : variants) {
        std::string name = "loop" + std::to_string(&v - variants.data()) + ".csv";
        SCOPED_TRACE(name);
        auto r = run_master(sb, with(with({"run", ssd, "--step", "0.1", "--record", "A.u", "--record", "B.u", "-o", name,
                                           "--no-progress"},
                                          kGains.sets()),
                                     v));
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.err.find("algebraic loop (direct feedthrough in a cycle): A.u -> A.y -> B.u -> B.y -> A.u; solved "
                             "by"),
                  std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("10 steps solved"), std::string::npos) << r.err;
        expect_at_fixed_point(result_table(sb.cwd + "/" + name), kGains);
    }
    // In-process and isolated runs make the same calls: the same rows.
    EXPECT_EQ(read_text(sb.cwd + "/loop0.csv"), read_text(sb.cwd + "/loop4.csv"));
}

TEST(Loops, DelayOptionKeepsTheOneStepDelay) {
    Sandbox sb;
    auto ssd = loop_system(sb);
    auto r = run_master(sb, with({"run", ssd, "--step", "0.1", "--loops", "delay", "-o", "d.csv"}, kGains.sets()));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("A.u -> A.y -> B.u -> B.y -> A.u; it is run without iteration, so the loop carries a one-step "
                         "delay\n"),
              std::string::npos)
        << r.err;
    ResultTable t = result_table(sb.cwd + "/d.csv");
    ASSERT_EQ(t.rows.size(), 11u);
    // Gauss-Seidel with the delay: A steps with B.y from t, B with A.y from t + h.
    double yb = kGains.y2(0);  // the initialization exchange still settles t = 0 (|a c| < 1)
    EXPECT_NEAR(t.at(0, "A.y"), kGains.y1(0), 1e-12);
    for (std::size_t i = 1; i < t.rows.size(); ++i) {
        const double time = 0.1 * static_cast<double>(i);
        double ya = kGains.a * yb + kGains.b + kGains.bt * time;
        yb = kGains.c * ya + kGains.d + kGains.dt * time;
        EXPECT_NEAR(t.at(i, "A.y"), ya, 1e-12);
        EXPECT_NEAR(t.at(i, "B.y"), yb, 1e-12);
        EXPECT_GT(std::abs(ya - kGains.y1(time)), 1e-3);  // visibly off the fixed point
    }
}

// A test input (--events) on a component of an iterated loop would be overwritten by the loop
// solver's own input values: refused, naming the variable and the way out (--loops delay), which
// then runs it.
TEST(Loops, TestInputOnAnIteratedLoopIsRefusedAndRunsWithTheDelay) {
    Sandbox sb;
    auto ssd = loop_system(sb);
    write_text(sb.files + "/e.events", "at 0.5 step A.u 1\n");
    auto r = run_master(sb, with({"run", ssd, "--step", "0.1", "--events", sb.files + "/e.events", "-o", "e.csv"},
                                 kGains.sets()));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("test input on A.u: its component is on an algebraic loop solved by iteration"),
              std::string::npos)
        << r.err;
    r = run_master(sb, with({"run", ssd, "--step", "0.1", "--loops", "delay", "--events", sb.files + "/e.events", "-o",
                             "e.csv"},
                            kGains.sets()));
    EXPECT_EQ(r.code, 0) << r.err;
}

TEST(Loops, NonConvergingLoopFailsWithOneLine) {
    Sandbox sb;
    auto ssd = loop_system(sb);
    // |a c| = 2: the fixed-point iteration diverges; Newton solves it (it is linear).
    Gains g{2, 1, 0, 1, 0, 0};
    auto r = run_master(sb, with({"run", ssd, "--step", "0.1", "-o", "fp.csv", "--loop-solver", "fixed-point"}, g.sets()));
    EXPECT_EQ(r.code, 1);
    std::smatch m;
    EXPECT_TRUE(std::regex_search(r.err, m,
                                  std::regex("\nrotorsim-master: " + sb.files +
                                             "/system.ssd: algebraic loop \\(B.u, A.u\\) did not converge at t=0 "
                                             "\\(residual [0-9.e+-]+, tolerance 1e-10, after 100 fixed-point "
                                             "iterations\\)\n$")))
        << r.err;
    r = run_master(sb, with({"run", ssd, "--step", "0.1", "-o", "nt.csv", "--record", "A.u"}, g.sets()));
    ASSERT_EQ(r.code, 0) << r.err;
    ResultTable t = result_table(sb.cwd + "/nt.csv");
    for (std::size_t i = 0; i < t.rows.size(); ++i) EXPECT_NEAR(t.at(i, "A.y"), g.y1(0), 1e-10);  // -1
    // a c = 1: the Newton matrix is singular (no or infinitely many solutions).
    Gains s{2, 1, 0, 0.5, 0, 0};
    r = run_master(sb, with({"run", ssd, "--step", "0.1", "-o", "sg.csv"}, s.sets()));
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(std::regex_search(r.err, m,
                                  std::regex("\nrotorsim-master: " + sb.files +
                                             "/system.ssd: algebraic loop \\(B.u, A.u\\) has a singular Newton matrix "
                                             "at t=0 \\(residual 1, tolerance 1e-10, after 1 Newton iteration\\)\n$")))
        << r.err;
    // A loop that converges at initialization but not within the iteration limit of a step.
    Gains late{0.5, 1, 2, -0.8, -1, 1};
    r = run_master(sb, with({"run", ssd, "--step", "0.1", "-o", "late.csv", "--loop-solver", "fixed-point",
                             "--loop-max-iterations", "3"},
                            late.sets()));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("did not converge at t="), std::string::npos) << r.err;
    EXPECT_EQ(count_lines(r.err.substr(r.err.rfind("rotorsim-master: " + sb.files))), 1u) << r.err;
}

TEST(Loops, WithoutFmuStateTheStepsCarryADelay) {
    Sandbox sb;
    loop_system(sb);
    std::string xml = replace(test_xml("Gain"), " canGetAndSetFMUstate=\"true\"", "");
    write_fmu(sb.files + "/resources/GainNoState.fmu", xml, "Gain", "Gain");
    write_text(sb.files + "/nostate.ssd",
               system_ssd({{"A", "GainNoState", "y"}, {"B", "GainNoState", "y"}}, {{"A.y", "B.u"}, {"B.y", "A.u"}}, 1));
    auto r = run_master(sb, with({"run", sb.files + "/nostate.ssd", "--step", "0.1", "-o", "n.csv"}, kGains.sets()));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("it is run without iteration in the steps, so the loop carries a one-step delay (no "
                         "canGetAndSetFMUstate: A, B); it is solved at initialization\n"),
              std::string::npos)
        << r.err;
    ResultTable t = result_table(sb.cwd + "/n.csv");
    EXPECT_NEAR(t.at(0, "A.y"), kGains.y1(0), 1e-10);  // solved at initialization
    EXPECT_GT(std::abs(t.at(5, "A.y") - kGains.y1(0.5)), 1e-3);
}

// ---- variable communication step ---------------------------------------------------------
// A fast lag (tau 1 ms, from 1) follows B.x; a slow one (tau 1 s) follows 1 - A.x.
const std::vector<std::string> kStiff = {"--set", "A.tau=1e-3", "--set", "A.x0=1", "--set", "B.k=-1",
                                         "--set", "B.c=1", "--no-progress"};

double interpolate(const ResultTable& t, const std::string& col, double time) {
    const std::size_t c = t.col(col);
    auto it = std::lower_bound(t.rows.begin(), t.rows.end(), time,
                               [](const std::vector<double>& row, double x) { return row[0] < x; });
    if (it == t.rows.begin()) return (*it)[c];
    if (it == t.rows.end()) return t.rows.back()[c];
    const auto& hi = *it;
    const auto& lo = *(it - 1);
    const double w = (time - lo[0]) / (hi[0] - lo[0]);
    return lo[c] + w * (hi[c] - lo[c]);
}

TEST(VariableStep, StiffPairRejectsStepsAndStaysWithinToleranceOfAFineReference) {
    Sandbox sb;
    auto ssd = setup_gain_lag_feedthrough(sb, system_ssd({{"A", "Lag", "x"}, {"B", "Lag", "x"}}, {{"B.x", "A.u"}, {"A.x", "B.u"}}, 2));
    const double tol = 1e-3;
    auto v = run_master(sb, with({"run", ssd, "--variable-step", "--tolerance", "1e-3", "--step", "0.1", "-o", "v.csv"},
                                 kStiff));
    ASSERT_EQ(v.code, 0) << v.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(v.err, m, std::regex("variable step: ([0-9]+) steps accepted, ([0-9]+) rejected")))
        << v.err;
    const std::size_t accepted = std::stoul(m[1]), rejected = std::stoul(m[2]);
    EXPECT_GT(rejected, 0u);  // the first step of 0.1 s cannot pass: A moves in milliseconds
    auto f = run_master(sb, with({"run", ssd, "--step", "2e-5", "-o", "ref.csv"}, kStiff));
    ASSERT_EQ(f.code, 0) << f.err;
    ResultTable var = result_table(sb.cwd + "/v.csv"), ref = result_table(sb.cwd + "/ref.csv");
    ASSERT_EQ(var.rows.size(), accepted + 1);  // a row at t0 and at every accepted point
    EXPECT_LT(accepted, 1000u);                // far fewer than the reference's 100000 steps
    EXPECT_DOUBLE_EQ(var.rows.back()[0], 2.0);
    double worst = 0;
    for (const auto& row : var.rows)
        for (const char* c : {"A.x", "B.x"}) worst = std::max(worst, std::abs(row[var.col(c)] - interpolate(ref, c, row[0])));
    EXPECT_LT(worst, tol);
    // The steps really vary: short in A's transient, long once it has settled.
    double shortest = 1, longest = 0;
    for (std::size_t i = 1; i < var.rows.size(); ++i) {
        shortest = std::min(shortest, var.rows[i][0] - var.rows[i - 1][0]);
        longest = std::max(longest, var.rows[i][0] - var.rows[i - 1][0]);
    }
    EXPECT_GT(longest, 10 * shortest);
}

TEST(VariableStep, WithoutFmuStateItFallsBackToTheFixedStep) {
    Sandbox sb;
    auto fmu = test_fmu("Feedthrough");  // canHandleVariableCommunicationStepSize, no FMU state
    auto a = run_master(sb, {"run", fmu, "--variable-step", "-o", "a.csv"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_NE(a.err.find("rotorsim-master: note: " + fmu +
                         ": --variable-step needs canHandleVariableCommunicationStepSize and canGetAndSetFMUstate on "
                         "every FMU (not Feedthrough): running with the fixed step 0.1\n"),
              std::string::npos)
        << a.err;
    auto b = run_master(sb, {"run", fmu, "-o", "b.csv"});
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(read_text(sb.cwd + "/a.csv"), read_text(sb.cwd + "/b.csv"));
}

}  // namespace

namespace {

TEST(VariableStep, StepsStayWithinMinAndMaxStep) {
    Sandbox sb;
    auto ssd = setup_gain_lag_feedthrough(sb, system_ssd({{"A", "Lag", "x"}, {"B", "Lag", "x"}}, {{"B.x", "A.u"}, {"A.x", "B.u"}}, 2));
    // 0.01 s is far too long for A's 1 ms transient: those steps are taken anyway, and said so.
    auto r = run_master(sb, with({"run", ssd, "--variable-step", "--tolerance", "1e-3", "--step", "0.1", "--min-step",
                                  "0.01", "--max-step", "0.05", "-o", "v.csv"},
                                 kStiff));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("steps accepted at --min-step 0.01 above the tolerance\n"), std::string::npos) << r.err;
    ResultTable t = result_table(sb.cwd + "/v.csv");
    for (std::size_t i = 1; i + 1 < t.rows.size(); ++i) {
        const double h = t.rows[i][0] - t.rows[i - 1][0];
        EXPECT_GE(h, 0.01 * (1 - 1e-9));
        EXPECT_LE(h, 0.05 * (1 + 1e-9));
    }
    EXPECT_DOUBLE_EQ(t.rows.back()[0], 2.0);
    r = run_master(sb, {"run", ssd, "--step", "0.1", "--variable-step", "--min-step", "1", "--max-step", "0.5"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("rotorsim-master: usage: --min-step is larger than --max-step"), std::string::npos) << r.err;
}

}  // namespace
