// The streamed modelDescription parser against what the DOM-based one guaranteed: the whole file
// is checked as XML and against the schema before an FMI rule can be the reported error, and the
// chunked DOCTYPE/ENTITY scan misses nothing at chunk boundaries.
#include <gtest/gtest.h>

#include <algorithm>

#include "../test_support.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;
using master_test::replace;

namespace {

std::string stream_error(const std::string& xml) {
    master_test::Sandbox sb;
    master_test::write_text(sb.files + "/md.xml", xml);
    try {
        parse_model_description(sb.files + "/md.xml", std::string(MASTER_SCHEMA_DIR) + "/fmi2/fmi2ModelDescription.xsd",
                                "md.xml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

// Input u without a start value (an FMI rule, line 15).
std::string with_fmi_error() {
    return replace(master_test::test_xml("Feedthrough"), "<Real unit=\"m\" start=\"0\"/></ScalarVariable>\n    <ScalarVariable name=\"y\"",
                   "<Real unit=\"m\"/></ScalarVariable>\n    <ScalarVariable name=\"y\"");
}

}  // namespace

TEST(ModelDescriptionStream, FmiRuleAloneIsReported) {
    EXPECT_EQ(stream_error(with_fmi_error()), "md.xml: ScalarVariable \"u\" (line 15): input requires a start value");
}

TEST(ModelDescriptionStream, LaterSchemaViolationOutranksEarlierFmiRule) {
    EXPECT_EQ(stream_error(replace(with_fmi_error(), "<ModelStructure>", "<ModelStructure bogus=\"1\">"))
                  .rfind("md.xml: line 28: not valid against fmi2ModelDescription.xsd: Element 'ModelStructure', "
                         "attribute 'bogus'",
                         0),
              0u);
}

TEST(ModelDescriptionStream, LaterMalformedXmlOutranksEarlierFmiRuleAndSchemaViolation) {
    std::string xml = replace(with_fmi_error(), "<ModelStructure>", "<ModelStructure bogus=\"1\">");
    xml = replace(xml, "</ModelStructure>", "</ModelStructur>");
    EXPECT_EQ(stream_error(xml).rfind("md.xml: line 43: invalid XML: ", 0), 0u) << stream_error(xml);
}

TEST(ModelDescriptionStream, SchemaViolationBeyondLine65535HasItsLine) {
    // libxml2 keeps element lines in 16 bits; the streamed validator reports the parser's line.
    std::string xml = master_test::large_model_description(70000);
    const auto at = xml.rfind("variability=\"fixed\"");
    xml.replace(at, 19, "variability=\"bogus\"");
    const long line = 1 + static_cast<long>(std::count(xml.begin(), xml.begin() + static_cast<long>(at), '\n'));
    ASSERT_GT(line, 65535);
    EXPECT_EQ(stream_error(xml).rfind("md.xml: line " + std::to_string(line) + ": not valid against", 0), 0u)
        << stream_error(xml).substr(0, 200);
}

TEST(ModelDescriptionStream, DeclarationSplitAcrossReadChunksIsRefused) {
    const std::string good = master_test::test_xml("Feedthrough");
    const std::size_t chunk = 1 << 16;  // the scan's read size
    for (std::size_t before_boundary : {0, 1, 4, 8, 9}) {
        const std::string head = good + "<!-- ";
        std::string xml = head + std::string(chunk - before_boundary - head.size(), 'x') + "<!ENTITY y -->\n";
        ASSERT_EQ(xml.find("<!ENTITY"), chunk - before_boundary);
        EXPECT_EQ(stream_error(xml), "md.xml: line 45: ENTITY declaration not allowed (no DTDs or entities in untrusted XML)")
            << before_boundary;
    }
}
