// SSP 1.0 systems of two test FMUs: connections, .ssv and inline parameter sets, system
// connectors, Gauss-Seidel against Jacobi, .ssp archives, and rejected scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

const char* kHead = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="chain">
)";

// A.x (= 2 t via the .ssv) drives B.u; B.y = B.u. The system input "cmd" (3, from an inline
// system-level set) drives A.n; B.y is also the system output "out".
std::string chain_ssd(const std::string& connections_extra = "", const std::string& b_connectors_extra = "") {
    return std::string(kHead) + R"(  <ssd:System name="root">
    <ssd:Connectors>
      <ssd:Connector name="cmd" kind="input"><ssc:Integer/></ssd:Connector>
      <ssd:Connector name="out" kind="output"><ssc:Real/></ssd:Connector>
    </ssd:Connectors>
    <ssd:ParameterBindings>
      <ssd:ParameterBinding>
        <ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="system">
            <ssv:Parameters>
              <ssv:Parameter name="cmd"><ssv:Integer value="3"/></ssv:Parameter>
              <ssv:Parameter name="B.x0"><ssv:Real value="10"/></ssv:Parameter>
            </ssv:Parameters>
          </ssv:ParameterSet>
        </ssd:ParameterValues>
      </ssd:ParameterBinding>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="A" source="resources/Feedthrough.fmu">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="output"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="n" kind="input"/>
          <ssd:Connector name="m" kind="output"><ssc:Integer/></ssd:Connector>
          <ssd:Connector name="y" kind="output"/>
          <ssd:Connector name="u" kind="input"/>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/a.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="B" source="resources/Feedthrough.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="y" kind="output"/>
          <ssd:Connector name="k" kind="parameter"/>
)" + b_connectors_extra + R"(        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="B" startConnector="u" endElement="A" endConnector="x"/>
      <ssd:Connection startConnector="cmd" endElement="A" endConnector="n"/>
      <ssd:Connection startElement="B" startConnector="y" endConnector="out"/>
)" + connections_extra + R"(    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="org.example.rotorsim">
        <rs:Stepping xmlns:rs="urn:example:rotorsim:ssp" stepSize="0.25"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";
}

const char* kSsv = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="a">
  <ssv:Parameters>
    <ssv:Parameter name="k"><ssv:Real value="2" unit="m/s"/></ssv:Parameter>
    <ssv:Parameter name="label"><ssv:String value="A"/></ssv:Parameter>
    <ssv:Parameter name="not_there"><ssv:Real value="1"/></ssv:Parameter>
  </ssv:Parameters>
  <ssv:Units>
    <ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>
  </ssv:Units>
</ssv:ParameterSet>
)";

std::string setup(const Sandbox& sb, const std::string& ssd) {
    fs::create_directories(sb.files + "/resources");
    fs::copy_file(test_fmu("Feedthrough"), sb.files + "/resources/Feedthrough.fmu", fs::copy_options::overwrite_existing);
    write_text(sb.files + "/resources/a.ssv", kSsv);
    write_text(sb.files + "/SystemStructure.ssd", ssd);
    return sb.files + "/SystemStructure.ssd";
}

struct SspTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::size_t col(const std::string& n) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == n) return i;
        ADD_FAILURE() << "no column " << n;
        return 0;
    }
    double at(std::size_t row, const std::string& n) const { return std::stod(rows[row][col(n)]); }
};

SspTable ssp_table(const std::string& csv) {
    auto r = csv_rows(csv);
    SspTable t;
    t.header = r.at(0);
    t.rows.assign(r.begin() + 1, r.end());
    return t;
}

TEST(Ssp, GaussSeidelChainWithSsvInlineSetAndSystemConnectors) {
    Sandbox sb;
    auto ssd = setup(sb, chain_ssd());
    auto r = run_master(sb, {"run", ssd, "-o", "gs.csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    // The unmatched .ssv name and the unconnected input B.n are warned about, not fatal.
    EXPECT_NE(r.err.find("Parameter \"not_there\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("input B.n is not connected"), std::string::npos) << r.err;
    SspTable t = ssp_table(read_text(sb.cwd + "/gs.csv"));
    EXPECT_EQ(t.header.front(), "time");
    EXPECT_EQ(t.header.back(), "root.out");
    ASSERT_EQ(t.rows.size(), 5u);  // 0, 0.25, ..., 1 from the rotorsim annotation
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        double time = 0.25 * static_cast<double>(i);
        EXPECT_DOUBLE_EQ(t.at(i, "time"), time);
        EXPECT_NEAR(t.at(i, "A.x"), 2 * time, 1e-12);       // k = 2 from a.ssv
        EXPECT_NEAR(t.at(i, "B.y"), 2 * time, 1e-12);       // Gauss-Seidel: B sees A's new output
        EXPECT_NEAR(t.at(i, "root.out"), 2 * time, 1e-12);  // system output = B.y
        EXPECT_NEAR(t.at(i, "B.x"), 10 + time, 1e-12);      // B.x0 = 10 from the system-level set
        EXPECT_EQ(t.rows[i][t.col("A.m")], "6");            // cmd = 3 -> A.n -> m = 2 n
        EXPECT_EQ(t.rows[i][t.col("A.tag")], "\"A@3\"");
    }
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Ssp, JacobiDelaysTheCoupledSignalByExactlyOneStep) {
    Sandbox sb;
    auto ssd = setup(sb, chain_ssd());
    auto gs = run_master(sb, {"run", ssd, "-o", "gs.csv", "--algorithm", "gauss-seidel"});
    auto ja = run_master(sb, {"run", ssd, "-o", "ja.csv", "--algorithm", "jacobi"});
    ASSERT_EQ(gs.code, 0) << gs.err;
    ASSERT_EQ(ja.code, 0) << ja.err;
    SspTable g = ssp_table(read_text(sb.cwd + "/gs.csv")), j = ssp_table(read_text(sb.cwd + "/ja.csv"));
    ASSERT_EQ(g.rows.size(), j.rows.size());
    // Initialization propagates values in both algorithms.
    EXPECT_EQ(j.at(0, "B.y"), 0.0);
    for (std::size_t i = 1; i < j.rows.size(); ++i) {
        EXPECT_NEAR(j.at(i, "B.y"), g.at(i - 1, "B.y"), 1e-12) << "row " << i;  // one-step delay
        EXPECT_NEAR(j.at(i, "A.x"), g.at(i, "A.x"), 1e-12);                      // uncoupled: identical
        EXPECT_GT(g.at(i, "B.y") - j.at(i, "B.y"), 0.49);                        // = 2 h
    }
}

TEST(Ssp, SetOverridesBindingsAndSystemConnectorsCanBeSet) {
    Sandbox sb;
    auto ssd = setup(sb, chain_ssd());
    auto r = run_master(sb, {"run", ssd, "-o", "out.csv", "--set", "A.k=-1", "--set", "root.cmd=5", "--stop", "0.5",
                             "--step", "0.5", "--record", "B.t_local"});
    ASSERT_EQ(r.code, 0) << r.err;
    SspTable t = ssp_table(read_text(sb.cwd + "/out.csv"));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_NEAR(t.at(1, "A.x"), -0.5, 1e-12);
    EXPECT_EQ(t.rows[1][t.col("A.m")], "10");
    EXPECT_NEAR(t.at(1, "B.t_local"), 0.5, 1e-15);
}

TEST(Ssp, SspArchiveRunsLikeTheUnpackedSsd) {
    Sandbox sb;
    auto ssd = setup(sb, chain_ssd());
    write_zip(sb.files + "/chain.ssp", {{"SystemStructure.ssd", chain_ssd()},
                                        {"resources/Feedthrough.fmu", read_text(test_fmu("Feedthrough"))},
                                        {"resources/a.ssv", kSsv}});
    auto a = run_master(sb, {"run", ssd, "-o", "a.csv"});
    auto b = run_master(sb, {"run", sb.files + "/chain.ssp", "-o", "b.csv"});
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(read_text(sb.cwd + "/a.csv"), read_text(sb.cwd + "/b.csv"));
    EXPECT_NE(b.err.find(sb.files + "/chain.ssp: SystemStructure.ssd: input B.n is not connected"), std::string::npos)
        << b.err;
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(Ssp, AlgebraicLoopIsReportedAndRunWithADelayOrRefused) {
    Sandbox sb;
    setup(sb, chain_ssd());
    // A.y = A.u and B.y = B.u (direct feedthrough both): A.y -> B.u, B.y -> A.u is a real loop.
    std::string loop = replace(chain_ssd(), R"(<ssd:Connection startElement="B" startConnector="u" endElement="A" endConnector="x"/>)",
                               R"(<ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u"/>
      <ssd:Connection startElement="B" startConnector="y" endElement="A" endConnector="u"/>)");
    loop = replace(loop, R"(<ssd:Connection startElement="B" startConnector="y" endConnector="out"/>)", "");
    write_text(sb.files + "/loop.ssd", loop);
    auto r = run_master(sb, {"run", sb.files + "/loop.ssd", "-o", "out.csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: " + sb.files + "/loop.ssd: algebraic loop (direct feedthrough in a cycle): A.u -> "
                         "A.y -> B.u -> B.y -> A.u; it is run without iteration"),
              std::string::npos)
        << r.err;
    fs::remove(sb.cwd + "/out.csv");
    auto q = run_master(sb, {"run", sb.files + "/loop.ssd", "--refuse-loops"});
    EXPECT_EQ(q.code, 1);
    EXPECT_NE(q.err.find("rotorsim-master: " + sb.files + "/loop.ssd: algebraic loop"), std::string::npos) << q.err;
    EXPECT_NE(q.err.find("(refused by --refuse-loops)\n"), std::string::npos) << q.err;
}

// ---- rejected scenarios ------------------------------------------------------------------

void expect_rejected(const Sandbox& sb, const std::string& ssd_text, const std::string& expected) {
    auto ssd = setup(sb, ssd_text);
    RunOutput r = run_master(sb, {"run", ssd});
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("rotorsim-master: " + sb.files + "/SystemStructure.ssd: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected: " << expected << "\n got: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
}

TEST(SspRejected, UnknownConnector) {
    Sandbox sb;
    expect_rejected(sb, chain_ssd("      <ssd:Connection startElement=\"A\" startConnector=\"nope\" endElement=\"B\" endConnector=\"k\"/>\n"),
                    sb.files + "/SystemStructure.ssd: Connection (line 47): component \"A\" has no connector \"nope\"");
}

TEST(SspRejected, UnknownElement) {
    Sandbox sb;
    expect_rejected(sb, chain_ssd("      <ssd:Connection startElement=\"C\" startConnector=\"y\" endElement=\"B\" endConnector=\"k\"/>\n"),
                    "SystemStructure.ssd: Connection (line 47): unknown element \"C\"");
}

TEST(SspRejected, TypeMismatch) {
    Sandbox sb;
    expect_rejected(sb,
                    chain_ssd("      <ssd:Connection startElement=\"A\" startConnector=\"m\" endElement=\"B\" endConnector=\"b\"/>\n",
                              "          <ssd:Connector name=\"b\" kind=\"input\"/>\n"),
                    "SystemStructure.ssd: Connection (line 48): type mismatch: A.m is Integer, B.b is Boolean");
}

TEST(SspRejected, CausalityMismatchOutputToOutput) {
    Sandbox sb;
    expect_rejected(sb, chain_ssd("      <ssd:Connection startElement=\"A\" startConnector=\"y\" endElement=\"B\" endConnector=\"y\"/>\n"),
                    "SystemStructure.ssd: Connection (line 47): A.y (output) and B.y (output) cannot be connected");
}

TEST(SspRejected, ConnectorKindDiffersFromCausality) {
    Sandbox sb;
    expect_rejected(sb, chain_ssd("", "          <ssd:Connector name=\"x0\" kind=\"input\"/>\n"),
                    "SystemStructure.ssd: Connector \"B.x0\" (line 40): kind \"input\" but variable \"x0\" has causality "
                    "\"parameter\"");
}

TEST(SspRejected, ConnectorUnitDiffersFromVariable) {
    Sandbox sb;
    expect_rejected(sb, replace(chain_ssd(), "<ssd:Connector name=\"u\" kind=\"input\"><ssc:Real unit=\"m\"/>",
                                "<ssd:Connector name=\"u\" kind=\"input\"><ssc:Real unit=\"ft\"/>"),
                    "Connector \"B.u\" (line 37): unit \"ft\" but variable \"u\" has unit \"m\" (no unit conversion)");
}

TEST(SspRejected, TwoSourcesForOneInput) {
    Sandbox sb;
    expect_rejected(sb, chain_ssd("      <ssd:Connection startElement=\"A\" startConnector=\"y\" endElement=\"B\" endConnector=\"u\"/>\n"),
                    "Connection (line 47): B.u already has an incoming connection");
}

TEST(SspRejected, SchemaInvalidElementOrder) {
    Sandbox sb;
    // ParameterBindings after Elements (OMSimulator#1317's mistake).
    std::string s = chain_ssd();
    auto a = s.find("    <ssd:ParameterBindings>");
    auto b = s.find("    </ssd:ParameterBindings>\n") + std::string("    </ssd:ParameterBindings>\n").size();
    std::string pb = s.substr(a, b - a);
    s.erase(a, b - a);
    s = replace(s, "    <ssd:Connections>", pb + "    <ssd:Connections>");
    expect_rejected(sb, s, "SystemStructure.ssd: line 31: not valid against SystemStructureDescription.xsd: Element "
                           "'{http://ssp-standard.org/SSP1/SystemStructureDescription}ParameterBindings': This element "
                           "is not expected.");
}

TEST(SspRejected, NotAnSsp1File) {
    Sandbox sb;
    expect_rejected(sb, replace(chain_ssd(), "xmlns:ssd=\"http://", "xmlns:ssd=\"https://"),
                    "SystemStructure.ssd: <SystemStructureDescription> (line 4): not an SSP 1.x system structure");
}

TEST(SspRejected, SsvValueOfTheWrongType) {
    Sandbox sb;
    auto ssd = setup(sb, chain_ssd());
    write_text(sb.files + "/resources/a.ssv", replace(kSsv, "<ssv:String value=\"A\"/>", "<ssv:Integer value=\"1\"/>"));
    RunOutput r = run_master(sb, {"run", ssd});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("SystemStructure.ssd: resources/a.ssv: Parameter \"label\" (line 6): ssv:Integer value for "
                         "String variable A.label"),
              std::string::npos)
        << r.err;
}

TEST(SspRejected, SspWithoutSystemStructure) {
    Sandbox sb;
    write_zip(sb.files + "/x.ssp", {{"Other.ssd", chain_ssd()}});
    RunOutput r = run_master(sb, {"run", sb.files + "/x.ssp"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "rotorsim-master: " + sb.files + "/x.ssp: SystemStructure.ssd: missing at the archive root\n");
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
}

TEST(SspRejected, SspSourceLeavingTheArchive) {
    Sandbox sb;
    write_zip(sb.files + "/x.ssp", {{"SystemStructure.ssd", replace(chain_ssd(), "source=\"resources/Feedthrough.fmu\"",
                                                                    "source=\"../../Feedthrough.fmu\"")}});
    RunOutput r = run_master(sb, {"run", sb.files + "/x.ssp"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("x.ssp: SystemStructure.ssd: Component \"A\" (line 23): source \"../../Feedthrough.fmu\": leaves "
                         "the .ssp archive"),
              std::string::npos)
        << r.err;
}

}  // namespace
