#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

namespace {

ModelDescription parse_text(const std::string& xml) {
    master_test::Sandbox sb;
    master_test::write_text(sb.files + "/md.xml", xml);
    return parse_model_description(sb.files + "/md.xml", std::string(MASTER_SCHEMA_DIR) + "/fmi2/fmi2ModelDescription.xsd",
                                   "md.xml");
}

std::string error_of(const std::string& xml) {
    try {
        parse_text(xml);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(ModelDescription, ParsesTheFeedthroughTestFmu) {
    ModelDescription md = parse_text(master_test::test_xml("Feedthrough"));
    EXPECT_EQ(md.guid, "{8c4e810f-3df3-4a00-8276-176fa3c9f000}");
    ASSERT_TRUE(md.co_simulation);
    EXPECT_EQ(md.co_simulation->model_identifier, "Feedthrough");
    EXPECT_TRUE(md.co_simulation->can_handle_variable_step);
    EXPECT_EQ(md.log_categories, (std::vector<std::string>{"logAll", "logStatusError"}));
    ASSERT_EQ(md.variables.size(), 12u);
    const ScalarVariable* k = md.find("k");
    ASSERT_NE(k, nullptr);
    EXPECT_EQ(k->value_reference, 2u);
    EXPECT_EQ(k->initial, "exact");  // default for parameter
    EXPECT_EQ(k->unit, "m/s");
    EXPECT_EQ(*k->start, "1");
    EXPECT_EQ(md.find("y")->initial, "calculated");
    EXPECT_EQ(md.find("u")->initial, "");
    EXPECT_EQ(md.find("t_local")->variability, "continuous");
    ASSERT_EQ(md.outputs.size(), 5u);
    EXPECT_EQ(*md.outputs[0].dependencies, std::vector<std::size_t>{1});
    EXPECT_TRUE(md.outputs[1].dependencies->empty());
    EXPECT_EQ(md.initial_unknowns, (std::vector<std::size_t>{2, 5, 8, 10, 12}));
    EXPECT_EQ(*md.default_experiment.step_size, 0.1);
}

TEST(ModelDescription, RulesTheSchemaCannotExpress) {
    const std::string good = master_test::test_xml("Feedthrough");
    using master_test::replace;
    EXPECT_NE(error_of(replace(good, "<Integer start=\"0\"/>", "<Integer/>")).find("input requires a start value"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "name=\"m\" valueReference=\"1\" causality=\"output\" variability=\"discrete\"",
                               "name=\"m\" valueReference=\"1\" causality=\"output\""))
                  .find("Integer variable cannot have variability \"continuous\""),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "<Real unit=\"m/s\" start=\"1\"/>", "<Real unit=\"m/s\"/>"))
                  .find("initial=\"exact\" requires a start value"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "<Real unit=\"m\" start=\"0\"/></ScalarVariable>\n    <ScalarVariable name=\"y\"",
                               "<Real unit=\"km\" start=\"0\"/></ScalarVariable>\n    <ScalarVariable name=\"y\""))
                  .find("unit \"km\" is not defined in UnitDefinitions"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "<Unknown index=\"5\"/>\n", "")).find("\"x\" (index 5) must be listed"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "<Unknown index=\"5\"/>\n      <Unknown index=\"8\"/>",
                               "<Unknown index=\"8\"/>\n      <Unknown index=\"5\"/>"))
                  .find("sorted and unique"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "dependencies=\"1\" dependenciesKind=\"dependent\"",
                               "dependencies=\"1\" dependenciesKind=\"dependent fixed\""))
                  .find("dependenciesKind has 2 items, dependencies has 1"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "dependencies=\"7\"/>\n      <Unknown index=\"10\"",
                               "dependencies=\"9 7\"/>\n      <Unknown index=\"10\""))
                  .find("strictly ascending"),
              std::string::npos);
    EXPECT_NE(error_of(replace(good, "<Unknown index=\"2\" dependencies", "<Unknown index=\"3\" dependencies"))
                  .find("ModelStructure/Outputs/Unknown (line 30): index 3 (\"k\") has causality \"parameter\", not output"),
              std::string::npos);
}

TEST(ModelDescription, MessagesNameFileLineAndElement) {
    std::string e = error_of(master_test::replace(master_test::test_xml("Feedthrough"), "name=\"t_local\"", "name=\"u\""));
    EXPECT_EQ(e, "md.xml: ScalarVariable \"u\" (line 20): duplicate variable name");
}
