// Broken FMUs and options, each rejected with one line naming the file and the element or
// entry, exit code 1, nothing left in TMPDIR and nothing created in the working directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "../test_support.hpp"

using namespace master_test;
namespace fs = std::filesystem;

namespace {

struct Rejected {
    RunOutput r;
};

// Runs `args` and checks the contract every rejection shares.
void expect_rejected(const Sandbox& sb, const std::vector<std::string>& args, const std::string& expected) {
    RunOutput r = run_master(sb, args);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(r.err.rfind("rotorsim-master: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "expected: " << expected << "\n got: " << r.err;
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty()) << "left in TMPDIR";
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty()) << "created in cwd";
    // Nothing may appear next to the inputs either (zip-slip targets).
    for (const auto& f : Sandbox::listing(sb.root))
        EXPECT_TRUE(f.rfind("files", 0) == 0 || f == "tmp" || f == "cwd") << "unexpected " << f;
}

std::string good_xml() { return test_xml("Feedthrough"); }

TEST(Negative, MissingFile) {
    Sandbox sb;
    expect_rejected(sb, {"run", sb.files + "/nope.fmu"}, sb.files + "/nope.fmu: no such file");
}

TEST(Negative, NotAZip) {
    Sandbox sb;
    write_text(sb.files + "/bad.fmu", "this is not a zip archive");
    expect_rejected(sb, {"run", sb.files + "/bad.fmu"}, sb.files + "/bad.fmu: not a readable zip archive");
}

TEST(Negative, UnknownFileType) {
    Sandbox sb;
    write_text(sb.files + "/x.txt", "");
    expect_rejected(sb, {"run", sb.files + "/x.txt"}, "x.txt: unknown file type (expected .fmu, .ssd or .ssp)");
}

TEST(Negative, NoModelDescription) {
    Sandbox sb;
    write_zip(sb.files + "/a.fmu", {{"binaries/linux64/Feedthrough.so", read_text(test_so("Feedthrough"))}});
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "a.fmu: modelDescription.xml: missing at the archive root");
}

TEST(Negative, NoBinary) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", good_xml(), "", "");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: binaries/linux64/Feedthrough.so: missing (modelIdentifier \"Feedthrough\"; found no "
                    "binaries/linux64 folder)");
}

TEST(Negative, WrongModelIdentifier) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "modelIdentifier=\"Feedthrough\"", "modelIdentifier=\"Other\""),
              "Feedthrough", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: binaries/linux64/Other.so: missing (modelIdentifier \"Other\"; found Feedthrough.so)");
}

TEST(Negative, MissingFmi2Function) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", good_xml(), "NoCancelStep", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: binaries/linux64/Feedthrough.so: missing function fmi2CancelStep");
}

TEST(Negative, NotWellFormedXml) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "</ModelVariables>", "</ModelVariablez>"), "Feedthrough",
              "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "a.fmu: modelDescription.xml: line 27: invalid XML: ");
}

TEST(Negative, SchemaInvalidXml) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "<ModelStructure>", "<ModelStructure bogus=\"1\">"),
              "Feedthrough", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: modelDescription.xml: line 28: not valid against fmi2ModelDescription.xsd: ");
}

TEST(Negative, WrongFmiVersion) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "fmiVersion=\"2.0\"", "fmiVersion=\"2.0.1\""), "Feedthrough",
              "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "a.fmu: modelDescription.xml: line 3: not valid against fmi2ModelDescription.xsd: Element 'fmiModelDescription', attribute 'fmiVersion'");
}

TEST(Negative, OutputMissingFromModelStructure) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "<Unknown index=\"5\" dependencies=\"\"/>", ""), "Feedthrough",
              "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: modelDescription.xml: ModelStructure/Outputs (line 29): output \"x\" (index 5) is not "
                    "listed");
}

TEST(Negative, InputWithoutStart) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "<Real unit=\"m\" start=\"0\"/></ScalarVariable>\n    <ScalarVariable name=\"y\"",
                                           "<Real unit=\"m\"/></ScalarVariable>\n    <ScalarVariable name=\"y\""),
              "Feedthrough", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: modelDescription.xml: ScalarVariable \"u\" (line 15): input requires a start value");
}

TEST(Negative, IllegalCausalityVariability) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu",
              replace(good_xml(), "name=\"k\" valueReference=\"2\" causality=\"parameter\" variability=\"fixed\"",
                      "name=\"k\" valueReference=\"2\" causality=\"parameter\""),
              "Feedthrough", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "ScalarVariable \"k\" (line 17): causality \"parameter\" with variability \"continuous\" is not "
                    "allowed");
}

TEST(Negative, DuplicateVariableName) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "name=\"t_local\"", "name=\"x0\""), "Feedthrough", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "ScalarVariable \"x0\" (line 20): duplicate variable name");
}

TEST(Negative, ExternalEntity) {
    Sandbox sb;
    std::string xml = replace(good_xml(), "<fmiModelDescription",
                              "<!DOCTYPE fmiModelDescription [<!ENTITY xxe SYSTEM \"file:///etc/passwd\">]>\n"
                              "<fmiModelDescription");
    xml = replace(xml, "modelName=\"Feedthrough\"", "modelName=\"&xxe;\"");
    write_fmu(sb.files + "/a.fmu", xml, "Feedthrough", "Feedthrough");
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: modelDescription.xml: line 2: DOCTYPE declaration not allowed (no DTDs or entities in "
                    "untrusted XML)");
}

TEST(Negative, GuidMismatchFailsInstantiate) {
    Sandbox sb;
    write_fmu(sb.files + "/a.fmu", replace(good_xml(), "f000}", "ffff}"), "Feedthrough", "Feedthrough");
    RunOutput r = run_master(sb, {"run", sb.files + "/a.fmu"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("[Feedthrough] fmi2Error logStatusError: wrong type or GUID\n"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("a.fmu: instance \"Feedthrough\": fmi2Instantiate failed (returned NULL; GUID "), std::string::npos)
        << r.err;
    EXPECT_TRUE(Sandbox::listing(sb.tmp).empty());
    EXPECT_TRUE(Sandbox::listing(sb.cwd).empty());
}

// ---- zip safety: the hostile entry is refused before anything is written ----------------

std::vector<ZipEntry> valid_entries() {
    return {{"modelDescription.xml", good_xml()}, {"binaries/linux64/Feedthrough.so", read_text(test_so("Feedthrough"))}};
}

TEST(Negative, ZipEntryWithDotDot) {
    Sandbox sb;
    auto e = valid_entries();
    e.push_back({"resources/../../../../evil.txt", "owned"});
    write_zip(sb.files + "/a.fmu", e);
    expect_rejected(sb, {"run", sb.files + "/a.fmu"},
                    "a.fmu: resources/../../../../evil.txt: unsafe zip entry: path leaves the extraction folder");
    EXPECT_FALSE(fs::exists(sb.root + "/evil.txt"));
    EXPECT_FALSE(fs::exists(fs::path(sb.tmp).parent_path().parent_path() / "evil.txt"));
}

TEST(Negative, ZipEntryWithAbsolutePath) {
    Sandbox sb;
    auto e = valid_entries();
    const std::string target = sb.root + "/absolute.txt";
    e.push_back({target, "owned"});
    write_zip(sb.files + "/a.fmu", e);
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "a.fmu: " + target + ": unsafe zip entry: absolute path");
    EXPECT_FALSE(fs::exists(target));
}

TEST(Negative, ZipEntryThatIsASymlink) {
    Sandbox sb;
    auto e = valid_entries();
    e.push_back({"resources/link", sb.root, true});
    write_zip(sb.files + "/a.fmu", e);
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "a.fmu: resources/link: unsafe zip entry: symbolic link");
}

TEST(Negative, ZipEntryWithBackslash) {
    Sandbox sb;
    auto e = valid_entries();
    e.push_back({"resources\\..\\evil.txt", "owned"});
    write_zip(sb.files + "/a.fmu", e);
    expect_rejected(sb, {"run", sb.files + "/a.fmu"}, "unsafe zip entry: backslash in entry name");
}

// ---- options -----------------------------------------------------------------------------

TEST(Negative, SetUnknownVariable) {
    Sandbox sb;
    expect_rejected(sb, {"run", test_fmu("Feedthrough"), "--set", "nope=1"},
                    test_fmu("Feedthrough") + ": --set nope=1: no variable \"nope\"");
}

TEST(Negative, SetCalculatedOutput) {
    Sandbox sb;
    expect_rejected(sb, {"run", test_fmu("Feedthrough"), "--set", "y=1"},
                    "--set y=1: cannot set y: causality \"output\", initial \"calculated\"");
}

TEST(Negative, SetWrongType) {
    Sandbox sb;
    expect_rejected(sb, {"run", test_fmu("Feedthrough"), "--set", "b=yes"}, "--set b=yes: \"yes\" is not a valid Boolean value");
}

TEST(Negative, RecordUnknownVariable) {
    Sandbox sb;
    expect_rejected(sb, {"run", test_fmu("Feedthrough"), "--record", "zz"}, "--record zz: no variable \"zz\"");
}

TEST(Negative, StepNotDividingTheInterval) {
    Sandbox sb;
    expect_rejected(sb, {"run", test_fmu("Feedthrough"), "--step", "0.3", "-o", "out.csv"},
                    "--step: (stop - start) = 1 is not a whole number of steps of 0.3");
}

TEST(Negative, UsageErrorsExitWith2) {
    Sandbox sb;
    EXPECT_EQ(run_master(sb, {}).code, 2);
    EXPECT_EQ(run_master(sb, {"run"}).code, 2);
    EXPECT_EQ(run_master(sb, {"run", "x.fmu", "--algorithm", "newton"}).code, 2);
    EXPECT_EQ(run_master(sb, {"run", "x.fmu", "--stop", "soon"}).code, 2);
}

}  // namespace
