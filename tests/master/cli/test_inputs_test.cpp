// Test inputs end to end (--events, --input): on Feedthrough (y = u over each step, so the row at
// t_k shows the input applied at t_(k-1), and the t0 row the one applied at initialization) the
// result columns must be the analytic sequences exactly; in a system the test input adds to
// what the connection delivers, with Gauss-Seidel and Jacobi; bad files are refused with one line
// naming file and line, before any row is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

struct InputsTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::size_t col(const std::string& n) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == n) return i;
        ADD_FAILURE() << "no column " << n;
        return 0;
    }
    double at(std::size_t row, const std::string& n) const { return std::stod(rows.at(row).at(col(n))); }
};

InputsTable inputs_table(const std::string& csv) {
    auto r = csv_rows(csv);
    InputsTable t;
    t.header = r.at(0);
    t.rows.assign(r.begin() + 1, r.end());
    return t;
}

// The input Feedthrough saw over the step that ends at row k's time.
double applied_before(const std::function<double(double)>& u, double t0, double h, std::size_t k) {
    return u(t0 + static_cast<double>(k == 0 ? 0 : k - 1) * h);
}

}  // namespace

TEST(TestInputs, EventsGiveTheAnalyticInputSequence) {
    Sandbox sb;
    write_text(sb.files + "/m.events",
               "# every verb on Feedthrough's input u; the grid is 0.125 s\n"
               "at 0 set u 1\n"
               "at 0.5 step u 0.25\n"
               "at 1 ramp u 1 duration 0.5\n"
               "at 2 doublet u amplitude 0.5 width 0.25\n"
               "at 2.5 3211 u amplitude 2 width 0.125   # edges 2.5, 2.875, 3.125, 3.25, 3.375\n"
               "at 3.5 sweep u amplitude 0.5 from 1 to 2 Hz duration 0.375 law linear\n"
               "at 1.5 set n 7\n"
               "at 0.75 set b true\n");
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--stop", "4", "--step", "0.125", "--events",
                             sb.files + "/m.events", "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // every change on the grid: no warning
    // The definitions, written out independently of the master's code.
    auto u = [](double t) {
        double v = 1;
        if (t >= 0.5) v += 0.25;
        if (t >= 1) v += std::min((t - 1) / 0.5, 1.0);
        if (t >= 2 && t < 2.25) v += 0.5;
        if (t >= 2.25 && t < 2.5) v -= 0.5;
        if (t >= 2.5 && t < 2.875) v += 2;
        if (t >= 2.875 && t < 3.125) v -= 2;
        if (t >= 3.125 && t < 3.25) v += 2;
        if (t >= 3.25 && t < 3.375) v -= 2;
        return v;
    };
    auto sweep = [](double t) {
        if (t < 3.5 || t > 3.875) return 0.0;
        const double tau = t - 3.5;
        return 0.5 * std::sin(2 * std::numbers::pi * (1 * tau + (2 - 1) * tau * tau / (2 * 0.375)));
    };
    InputsTable t = inputs_table(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(t.rows.size(), 33u);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
        const double tu = 0.125 * static_cast<double>(k == 0 ? 0 : k - 1);
        ASSERT_EQ(t.at(k, "time"), 0.125 * static_cast<double>(k));
        if (tu < 3.5) EXPECT_EQ(t.at(k, "y"), u(tu)) << "row " << k;
        else EXPECT_NEAR(t.at(k, "y"), u(tu) + sweep(tu), 1e-14) << "row " << k;
        EXPECT_EQ(t.at(k, "m"), tu >= 1.5 ? 14 : 0) << "row " << k;  // m = 2 n
        EXPECT_EQ(t.at(k, "nb"), tu >= 0.75 ? 0 : 1) << "row " << k;
    }
    // The sweep is really there: at tau = 0.125 its phase is 2 pi (0.125 + 0.125^2 / 0.75).
    EXPECT_NEAR(t.at(30, "y") - 1 - 0.25 - 1, 0.5 * std::sin(2 * std::numbers::pi * (0.125 + 0.015625 / 0.75)), 1e-14);
}

TEST(TestInputs, AnEventBetweenCommunicationPointsTakesEffectAtTheNextAndIsWarnedAbout) {
    Sandbox sb;
    write_text(sb.files + "/e.events", "at 0.25 step u 2\n");
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--events", sb.files + "/e.events", "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + sb.files + "/e.events: line 1: step: t=0.25 is between communication points "
                         "(step 0.1); the change takes effect at t=0.30000000000000004"),
              std::string::npos)
        << r.err;
    InputsTable t = inputs_table(read_text(sb.cwd + "/out.csv"));
    for (std::size_t k = 0; k < t.rows.size(); ++k)
        EXPECT_EQ(t.at(k, "y"), k >= 4 ? 2 : 0) << "row " << k;  // applied from t_3 = 0.3, seen at t_4
}

TEST(TestInputs, InputTableLinearAndHoldAtEveryGridPoint) {
    Sandbox sb;
    // Off-grid row times, a jump at 0.3 (the later row wins from then on), a Boolean and an
    // Integer column (always held), and an end before the run's stop (the last row is held).
    write_text(sb.files + "/in.csv", "time,u,n,b\n0.05,-1,1,0\n0.3,3,2,1\n0.3,-1,5,0\n0.72,1.1,9,true\n");
    const std::vector<double> tt{0.05, 0.3, 0.3, 0.72}, uu{-1, 3, -1, 1.1};
    const std::vector<int> nn{1, 2, 5, 9}, bb{0, 1, 0, 1};
    auto row = [&](double t) {  // the last row at or before t (the first row before the table)
        std::size_t k = 0;
        for (std::size_t i = 0; i < tt.size(); ++i)
            if (tt[i] <= t) k = i;
        return k;
    };
    auto linear = [&](double t) {
        std::size_t k = row(t);
        if (t <= tt[k] || k + 1 == tt.size()) return uu[k];
        return uu[k] + (t - tt[k]) / (tt[k + 1] - tt[k]) * (uu[k + 1] - uu[k]);
    };
    for (const std::string mode : {"linear", "hold"}) {
        auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--input", sb.files + "/in.csv",
                                 "--input-interpolation", mode, "-o", mode + ".csv"});
        ASSERT_EQ(r.code, 0) << r.err;
        InputsTable t = inputs_table(read_text(sb.cwd + "/" + mode + ".csv"));
        ASSERT_EQ(t.rows.size(), 11u);
        for (std::size_t k = 0; k < t.rows.size(); ++k) {
            const double tu = 0.1 * static_cast<double>(k == 0 ? 0 : k - 1);  // as the master computes t_i
            const std::size_t j = row(tu);
            EXPECT_EQ(t.at(k, "y"), mode == "linear" ? linear(tu) : uu[j]) << mode << " row " << k;
            EXPECT_EQ(t.at(k, "m"), 2 * nn[j]) << mode << " row " << k;
            EXPECT_EQ(t.at(k, "nb"), 1 - bb[j]) << mode << " row " << k;
        }
        // Spot checks of the rule itself: t = 0.2 lies 0.15 / 0.25 of the way from -1 to 3; from 0.3
        // on the later row (-1) starts the next segment; past 0.72 the last row holds.
        if (mode == "linear") {
            EXPECT_NEAR(t.at(3, "y"), -1 + 0.6 * 4, 1e-15);
            EXPECT_NEAR(t.at(5, "y"), -1 + (0.4 - 0.3) / 0.42 * 2.1, 1e-15);
        } else {
            EXPECT_EQ(t.at(3, "y"), -1);
        }
        // u at t_3 = 0.30000000000000004: the later row of the jump (linear: 4e-17 s into its segment).
        EXPECT_NEAR(t.at(4, "y"), -1, 1e-15);
        EXPECT_EQ(t.at(10, "y"), 1.1);
    }
}

TEST(TestInputs, ATunableParameterChangesBetweenSteps) {
    Sandbox sb;
    // Feedthrough with k tunable: x = x0 + k (t - t0), computed with the k of the step.
    std::string xml = replace(test_xml("Feedthrough"),
                              R"(name="k" valueReference="2" causality="parameter" variability="fixed")",
                              R"(name="k" valueReference="2" causality="parameter" variability="tunable")");
    write_fmu(sb.files + "/tunable.fmu", xml, "Feedthrough", "Feedthrough");
    write_text(sb.files + "/k.events", "at 0.5 step k 2   # k = 1 + 2 from 0.5 on\n");
    auto r = run_master(sb, {"run", sb.files + "/tunable.fmu", "--step", "0.125", "--events", sb.files + "/k.events",
                             "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    InputsTable t = inputs_table(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(t.rows.size(), 9u);
    for (std::size_t k = 0; k < t.rows.size(); ++k) {
        const double time = 0.125 * static_cast<double>(k), before = time - 0.125;
        EXPECT_EQ(t.at(k, "x"), (k > 0 && before >= 0.5 ? 3 : 1) * time) << "row " << k;
    }
}

namespace {

// A.y -> B.u, two Feedthroughs; A.u is not connected.
std::string two_feedthroughs(const Sandbox& sb) {
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu", fs::copy_options::overwrite_existing);
    write_text(sb.files + "/SystemStructure.ssd", R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="pair">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="A" source="resources/Feedthrough.fmu">
        <ssd:Connectors><ssd:Connector name="y" kind="output"/></ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="B" source="resources/Feedthrough.fmu">
        <ssd:Connectors><ssd:Connector name="u" kind="input"/></ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1.5"/>
</ssd:SystemStructureDescription>
)");
    return sb.files + "/SystemStructure.ssd";
}

}  // namespace

TEST(TestInputs, OnAConnectedInputTheTestInputAddsToTheConnectionWithGaussSeidelAndJacobi) {
    Sandbox sb;
    const std::string ssd = two_feedthroughs(sb);
    write_text(sb.files + "/e.events", "at 0 set A.u 1\nat 0.25 step A.u 1\nat 0.5 step B.u 10\nat 0 step B.u 100\n"
                                       "at 0.75 step B.u -100\n");
    auto au = [](double t) { return t >= 0.25 ? 2.0 : 1.0; };
    auto off = [](double t) { return (t >= 0.5 ? 10.0 : 0.0) + (t < 0.75 ? 100.0 : 0.0); };
    for (const std::string alg : {"gauss-seidel", "jacobi"}) {
        auto r = run_master(sb, {"run", ssd, "--step", "0.25", "--algorithm", alg, "--events", sb.files + "/e.events",
                                 "-o", alg + ".csv"});
        ASSERT_EQ(r.code, 0) << r.err;
        // A.u has a value now: no "not connected" warning.
        EXPECT_EQ(r.err.find("A.u is not connected"), std::string::npos) << r.err;
        InputsTable t = inputs_table(read_text(sb.cwd + "/" + alg + ".csv"));
        ASSERT_EQ(t.rows.size(), 7u);
        for (std::size_t k = 0; k < t.rows.size(); ++k) {
            const double h = 0.25;
            const double ay = applied_before(au, 0, h, k);  // A.y at row k
            EXPECT_EQ(t.at(k, "A.y"), ay) << alg << " row " << k;
            // B's input over the step ending at row k (k = 0: at initialization): the connection
            // delivers A.y at the step's end (Gauss-Seidel, A stepped first) or at its start
            // (Jacobi), the test input its value at the step's start.
            double by;
            if (k == 0) by = au(0) + off(0);
            else if (alg == "gauss-seidel") by = ay + off(h * (k - 1));
            else by = applied_before(au, 0, h, k - 1) + off(h * (k - 1));
            EXPECT_EQ(t.at(k, "B.y"), by) << alg << " row " << k;
        }
    }
}

TEST(TestInputs, RefusedBeforeAnyRowWithOneLineNamingFileAndLine) {
    Sandbox sb;
    const std::string ssd = two_feedthroughs(sb);
    const std::string fmu = test_fmu("Feedthrough");
    struct Case {
        std::string model, text, expected;
        bool csv = false;
    };
    const std::string ev = sb.files + "/bad.events", csv = sb.files + "/bad.csv";
    const Case cases[] = {
        {fmu, "at 0 set u 1\nat 0.5 step uu 1\n", ev + ": line 2: no variable \"uu\""},
        {ssd, "at 0.5 step C.u 1\n", ev + ": line 1: \"C.u\" does not start with a component name followed by '.'"},
        {ssd, "\n\nat 0.5 step A.uu 1\n", ev + ": line 3: component \"A\" (" + sb.files +
                                              "/resources/Feedthrough.fmu) has no variable \"uu\""},
        {fmu, "at 1 step u 1\n", ev + ": line 1: time 1 is outside the run [0, 1)"},
        {fmu, "# before\nat -0.1 step u 1\n", ev + ": line 2: time -0.1 is outside the run [0, 1)"},
        {fmu, "at 0.5 step u 1.0.0\n", ev + ": line 1: the step's change: \"1.0.0\" is not a number"},
        {fmu, "at 0.5 set u abc\n", ev + ": line 1: \"abc\" is not a valid Real value for u"},
        {fmu, "at 0.5 set u NaN\n", ev + ": line 1: u: nan is not a finite number"},
        {fmu, "at 0.5 set y 1\n", ev + ": line 1: y cannot be set during the run: causality \"output\""},
        {fmu, "at 0.5 step k 1\n", ev + ": line 1: k cannot be set during the run: causality \"parameter\", "
                                        "variability \"fixed\""},
        {fmu, "at 0.5 step t_local 1\n", ev + ": line 1: t_local cannot be set during the run: causality \"local\""},
        {fmu, "at 0.5 step b 1\n", ev + ": line 1: step adds to a Real variable; b is Boolean"},
        {fmu, "at 0.5 jump u 1\n", ev + ": line 1: unknown verb \"jump\""},
        {ssd, "at 0.5 set B.u 1\n", ev + ": line 1: B.u is fed by a connection (" + ssd + ": Connection (line 14))"},
        {fmu, "time,u,y\n0,1,2\n", csv + ": line 1, column 3: y cannot be set during the run", true},
        {fmu, "time,u\n0,1\n0.5,x\n", csv + ": line 3, column 2: \"x\" is not a finite Real value for u", true},
        {ssd, "time,B.u\n0,1\n", csv + ": line 1, column 2: B.u is fed by a connection", true},
        {fmu, "time,u\n0,1\n-1,1\n", csv + ": line 3, column 1: time -1 is before the previous row's 0", true},
    };
    for (const auto& c : cases) {
        write_text(c.csv ? csv : ev, c.text);
        auto r = run_master(sb, {"run", c.model, c.csv ? "--input" : "--events", c.csv ? csv : ev, "-o", "out.csv"});
        EXPECT_EQ(r.code, 1) << c.text;
        EXPECT_EQ(r.err.rfind("rotorsim-master: " + c.expected, 0), 0u) << c.text << "\n  gave: " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_FALSE(fs::exists(sb.cwd + "/out.csv")) << c.text;
    }
    // Neither file may be the output.
    write_text(ev, "at 0 set u 1\n");
    auto r = run_master(sb, {"run", fmu, "--events", ev, "-o", ev});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("an input of this run"), std::string::npos) << r.err;
    EXPECT_EQ(read_text(ev), "at 0 set u 1\n");
}

TEST(TestInputs, SetEventsAndAnInputColumnMayNotBothGiveAVariable) {
    Sandbox sb;
    write_text(sb.files + "/e.events", "at 0.5 set u 1\n");
    write_text(sb.files + "/in.csv", "time,u\n0,1\n");
    auto r = run_master(sb, {"run", test_fmu("Feedthrough"), "--events", sb.files + "/e.events", "--input",
                             sb.files + "/in.csv", "-o", "out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(sb.files + "/in.csv: line 1, column 2: u also has `set` events"), std::string::npos) << r.err;
    // A step on top of a table column adds to it.
    write_text(sb.files + "/e.events", "at 0.5 step u 1\n");
    r = run_master(sb, {"run", test_fmu("Feedthrough"), "--events", sb.files + "/e.events", "--input",
                        sb.files + "/in.csv", "-o", "out.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    InputsTable t = inputs_table(read_text(sb.cwd + "/out.csv"));
    EXPECT_EQ(t.at(6, "y"), 2);
    EXPECT_EQ(t.at(5, "y"), 1);
}
