// Conformance of every FMU the project builds, through its C ABI only (dlopen), as a foreign FMI
// importer would use it. The rules are those of ../shared/notes/fmi2-cs-facts.md; the FMU list
// comes from the build (every rotorsim_add_fmu call), so a new FMU is covered automatically.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

#include <zip.h>

#include "fmu_loader.hpp"

using namespace rotorsim::test;

namespace {

std::vector<std::string> all_fmus() {
    std::vector<std::string> v;
    std::stringstream ss(ROTORSIM_TEST_FMUS);
    std::string item;
    while (std::getline(ss, item, ';'))
        if (!item.empty()) v.push_back(item);
    return v;
}

std::string fmu_name(const testing::TestParamInfo<std::string>& info) {
    std::string n = info.param.substr(info.param.find_last_of('/') + 1);
    return n.substr(0, n.find('.'));
}

class FmuConformance : public testing::TestWithParam<std::string> {
protected:
    void SetUp() override { fmu = std::make_unique<LoadedFmu>(GetParam()); }
    std::unique_ptr<LoadedFmu> fmu;
    const Fmi2Api& api() { return fmu->api(); }
};

const char* const kFmi2Functions[] = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus"};

}  // namespace

TEST_P(FmuConformance, exports_exactly_the_34_fmi2_functions) {
    const std::string out = command_output("nm -D --defined-only " + fmu->binary_path());
    std::set<std::string> exported;
    std::istringstream lines(out);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream f(line);
        std::string addr, type, name;
        f >> addr >> type >> name;
        if (type == "T" || type == "W" || type == "D" || type == "B" || type == "V" || type == "R" || type == "i")
            exported.insert(name);
    }
    const std::set<std::string> expected(std::begin(kFmi2Functions), std::end(kFmi2Functions));
    EXPECT_EQ(expected.size(), 34u);
    EXPECT_EQ(exported, expected) << out;
}

TEST_P(FmuConformance, needs_only_the_c_and_cxx_runtime_libraries) {
#if ROTORSIM_SANITIZED
    GTEST_SKIP() << "a sanitizer build links the sanitizer runtimes";
#else
    const std::string out = command_output("readelf -d " + fmu->binary_path());
    // The C and C++ runtimes only; ld-linux is glibc's own loader (thread-local storage lookups
    // bind to it), present wherever libc.so.6 is.
    const std::set<std::string> allowed = {"libc.so.6", "libm.so.6", "libstdc++.so.6", "libgcc_s.so.1",
                                           "ld-linux-x86-64.so.2"};
    std::istringstream lines(out);
    std::string line;
    int needed = 0;
    while (std::getline(lines, line)) {
        const auto at = line.find("(NEEDED)");
        if (at == std::string::npos) continue;
        const auto open = line.find('['), close = line.find(']');
        const std::string lib = line.substr(open + 1, close - open - 1);
        EXPECT_TRUE(allowed.count(lib)) << "unexpected dependency " << lib;
        ++needed;
    }
    EXPECT_GT(needed, 0) << out;
#endif
}

TEST_P(FmuConformance, model_description_validates_against_the_fmi2_schema) {
    const std::string cmd = "xmllint --noout --nonet --schema " ROTORSIM_FMI2_XSD " " + fmu->directory() +
                            "/modelDescription.xml 2>&1; echo status=$?";
    const std::string out = command_output(cmd);
    EXPECT_NE(out.find("status=0"), std::string::npos) << out;
    EXPECT_EQ(fmu->md().fmi_version, "2.0");
    EXPECT_TRUE(fmu->md().default_experiment.step_size.has_value()) << "every FMU states a DefaultExperiment step";
}

TEST_P(FmuConformance, archive_has_documentation_and_the_standard_layout) {
    namespace fs = std::filesystem;
    EXPECT_TRUE(fs::exists(fmu->directory() + "/modelDescription.xml"));
    EXPECT_TRUE(fs::exists(fmu->binary_path()));
    EXPECT_TRUE(fs::exists(fmu->directory() + "/documentation/index.html"));
    EXPECT_TRUE(fs::is_directory(fmu->directory() + "/resources"));
}

TEST_P(FmuConformance, archive_is_a_plain_zip_every_importer_can_read) {
    // Facts note section 10: store or deflate only, no encryption, no links, forward slashes;
    // and local headers consistent with the central directory (strict readers check that).
    int err = 0;
    zip_t* z = zip_open(GetParam().c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &err);
    ASSERT_NE(z, nullptr) << "libzip's consistency check failed, error " << err;
    const zip_int64_t n = zip_get_num_entries(z, 0);
    bool has_model_description = false;
    for (zip_int64_t i = 0; i < n; ++i) {
        zip_stat_t st;
        ASSERT_EQ(zip_stat_index(z, i, 0, &st), 0);
        const std::string name = st.name;
        has_model_description = has_model_description || name == "modelDescription.xml";
        EXPECT_TRUE(st.comp_method == ZIP_CM_STORE || st.comp_method == ZIP_CM_DEFLATE) << name;
        EXPECT_EQ(st.encryption_method, ZIP_EM_NONE) << name;
        EXPECT_EQ(name.find('\\'), std::string::npos) << name;
        EXPECT_NE(name.front(), '/') << name;
        EXPECT_EQ(name.find(".."), std::string::npos) << name;
        zip_uint8_t opsys;
        zip_uint32_t attributes;
        ASSERT_EQ(zip_file_get_external_attributes(z, i, 0, &opsys, &attributes), 0);
        if (opsys == ZIP_OPSYS_UNIX) {
            EXPECT_NE((attributes >> 16) & 0170000, 0120000u) << name << " is a link";
        }
    }
    EXPECT_TRUE(has_model_description);
    zip_close(z);
}

TEST_P(FmuConformance, platform_and_version_strings) {
    EXPECT_STREQ(api().GetTypesPlatform(), "default");
    EXPECT_STREQ(api().GetVersion(), "2.0");
}

TEST_P(FmuConformance, runs_its_default_experiment_with_finite_outputs) {
    fmi2Component c = fmu->instantiate();
    ASSERT_NE(c, nullptr) << fmu->log_text();
    const Experiment e = default_experiment(fmu->md());
    ASSERT_EQ(initialize(api(), c, e), fmi2OK) << fmu->log_text();
    const auto outputs = real_output_vrs(fmu->md());
    const int steps = static_cast<int>(std::lround((e.stop - e.start) / e.step));
    const auto rows = run_steps(api(), c, e.start, e.step, std::min(steps, 2000), outputs);
    for (const auto& row : rows)
        for (double v : row) ASSERT_TRUE(std::isfinite(v));
    fmi2Real t = -1;
    EXPECT_EQ(api().GetRealStatus(c, fmi2LastSuccessfulTime, &t), fmi2OK);
    EXPECT_NEAR(t, e.start + rows.size() * e.step, 1e-9);
    fmi2Boolean terminated = fmi2True;
    EXPECT_EQ(api().GetBooleanStatus(c, fmi2Terminated, &terminated), fmi2OK);
    EXPECT_EQ(terminated, fmi2False);
    EXPECT_EQ(api().Terminate(c), fmi2OK);
    api().FreeInstance(c);
}

TEST_P(FmuConformance, accepts_every_resource_uri_form) {
    for (bool triple : {true, false})
        for (bool trailing : {true, false}) {
            const std::string uri = fmu->resource_uri(triple, trailing);
            fmi2CallbackFunctions cb{nullptr, nullptr, nullptr, nullptr, nullptr};
            fmi2Component c = api().Instantiate("uri", fmi2CoSimulation, fmu->md().guid.c_str(), uri.c_str(), &cb,
                                                fmi2False, fmi2False);
            EXPECT_NE(c, nullptr) << uri;
            if (c) api().FreeInstance(c);
        }
}

TEST_P(FmuConformance, refuses_a_wrong_guid_or_model_exchange) {
    EXPECT_EQ(fmu->instantiate("bad", false, "{00000000-0000-0000-0000-000000000000}"), nullptr);
    EXPECT_NE(fmu->log_text().find("GUID"), std::string::npos) << fmu->log_text();
    EXPECT_EQ(fmu->instantiate("me", false, {}, fmi2ModelExchange), nullptr);
}

TEST_P(FmuConformance, rejects_calls_in_the_wrong_state_and_says_why) {
    fmi2Component c = fmu->instantiate();
    ASSERT_NE(c, nullptr);
    const auto outputs = real_output_vrs(fmu->md());
    std::vector<double> values(outputs.size());
    EXPECT_EQ(api().DoStep(c, 0.0, 0.1, fmi2True), fmi2Error);
    EXPECT_EQ(api().ExitInitializationMode(c), fmi2Error);
    EXPECT_EQ(api().Terminate(c), fmi2Error);
    if (!outputs.empty()) {
        EXPECT_EQ(api().GetReal(c, outputs.data(), outputs.size(), values.data()), fmi2Error);
    }
    EXPECT_NE(fmu->log_text().find("not allowed in state instantiated"), std::string::npos) << fmu->log_text();
    const Experiment e = default_experiment(fmu->md());
    ASSERT_EQ(initialize(api(), c, e), fmi2OK) << fmu->log_text();  // the refused calls did no harm
    EXPECT_EQ(api().SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0), fmi2Error);
    EXPECT_EQ(api().EnterInitializationMode(c), fmi2Error);
    EXPECT_EQ(api().CancelStep(c), fmi2Error);
    EXPECT_EQ(api().DoStep(c, e.start + 1.0, e.step, fmi2True), fmi2Error) << "wrong communication point";
    EXPECT_EQ(api().DoStep(c, e.start, -e.step, fmi2True), fmi2Error) << "negative step";
    const fmi2ValueReference unknown = 999999;
    fmi2Real r;
    EXPECT_EQ(api().GetReal(c, &unknown, 1, &r), fmi2Error);
    // A fixed parameter cannot change during the run.
    for (const auto& v : fmu->md().variables)
        if (v.causality == "parameter" && v.variability == "fixed" && v.type == "Real") {
            const double x = 1.0;
            EXPECT_EQ(api().SetReal(c, &v.value_reference, 1, &x), fmi2Error) << v.name;
            break;
        }
    EXPECT_EQ(api().DoStep(c, e.start, e.step, fmi2True), fmi2OK) << fmu->log_text();
    EXPECT_EQ(api().Terminate(c), fmi2OK);
    EXPECT_EQ(api().DoStep(c, e.start + e.step, e.step, fmi2True), fmi2Error);
    api().FreeInstance(c);
}

TEST_P(FmuConformance, fmu_state_restore_reproduces_a_run_bit_for_bit) {
    fmi2Component c = fmu->instantiate();
    ASSERT_NE(c, nullptr);
    const Experiment e = default_experiment(fmu->md());
    ASSERT_EQ(initialize(api(), c, e), fmi2OK);
    const auto outputs = real_output_vrs(fmu->md());
    run_steps(api(), c, e.start, e.step, 20, outputs);
    const double t_saved = e.start + 20 * e.step;
    fmi2FMUstate saved = nullptr;
    ASSERT_EQ(api().GetFMUstate(c, &saved), fmi2OK);
    const auto first = run_steps(api(), c, t_saved, e.step, 30, outputs);

    ASSERT_EQ(api().SetFMUstate(c, saved), fmi2OK);
    EXPECT_EQ(run_steps(api(), c, t_saved, e.step, 30, outputs), first);

    // Through serialisation, into a second instance: same bytes, same future.
    size_t size = 0;
    ASSERT_EQ(api().SerializedFMUstateSize(c, saved, &size), fmi2OK);
    std::vector<fmi2Byte> bytes(size);
    ASSERT_EQ(api().SerializeFMUstate(c, saved, bytes.data(), size), fmi2OK);
    fmi2Component other = fmu->instantiate("other");
    ASSERT_NE(other, nullptr);
    fmi2FMUstate restored = nullptr;
    ASSERT_EQ(api().DeSerializeFMUstate(other, bytes.data(), size, &restored), fmi2OK);
    ASSERT_EQ(api().SetFMUstate(other, restored), fmi2OK);
    EXPECT_EQ(run_steps(api(), other, t_saved, e.step, 30, outputs), first);

    // Overwriting an existing state in place, and freeing.
    EXPECT_EQ(api().GetFMUstate(c, &saved), fmi2OK);
    EXPECT_EQ(api().FreeFMUstate(c, &saved), fmi2OK);
    EXPECT_EQ(saved, nullptr);
    EXPECT_EQ(api().FreeFMUstate(other, &restored), fmi2OK);

    // Foreign bytes are refused with a reason, not a crash.
    std::vector<fmi2Byte> garbage(64, 'x');
    fmi2FMUstate bad = nullptr;
    EXPECT_EQ(api().DeSerializeFMUstate(c, garbage.data(), garbage.size(), &bad), fmi2Error);
    EXPECT_EQ(bad, nullptr);
    api().FreeInstance(other);
    api().FreeInstance(c);
}

TEST_P(FmuConformance, reset_returns_to_start_values_and_repeats_the_run) {
    fmi2Component c = fmu->instantiate();
    ASSERT_NE(c, nullptr);
    const Experiment e = default_experiment(fmu->md());
    const auto outputs = real_output_vrs(fmu->md());
    ASSERT_EQ(initialize(api(), c, e), fmi2OK);
    const auto first = run_steps(api(), c, e.start, e.step, 25, outputs);
    ASSERT_EQ(api().Reset(c), fmi2OK);
    ASSERT_EQ(initialize(api(), c, e), fmi2OK) << fmu->log_text();
    EXPECT_EQ(run_steps(api(), c, e.start, e.step, 25, outputs), first);
    api().FreeInstance(c);
}

TEST_P(FmuConformance, instances_share_no_state) {
    fmi2Component a = fmu->instantiate("a"), b = fmu->instantiate("b");
    ASSERT_TRUE(a && b);
    const Experiment e = default_experiment(fmu->md());
    const auto outputs = real_output_vrs(fmu->md());
    ASSERT_EQ(initialize(api(), a, e), fmi2OK);
    const auto alone = run_steps(api(), a, e.start, e.step, 10, outputs);
    api().FreeInstance(a);
    a = fmu->instantiate("a2");
    ASSERT_EQ(initialize(api(), a, e), fmi2OK);
    ASSERT_EQ(initialize(api(), b, e), fmi2OK);
    std::vector<std::vector<double>> interleaved;
    for (int i = 0; i < 10; ++i) {
        interleaved.push_back(run_steps(api(), a, e.start + i * e.step, e.step, 1, outputs)[0]);
        run_steps(api(), b, e.start + i * e.step, e.step, 1, outputs);
    }
    EXPECT_EQ(interleaved, alone);
    api().FreeInstance(a);
    api().FreeInstance(b);
}

TEST_P(FmuConformance, non_finite_input_fails_the_step_naming_it_and_keeps_the_last_good_state) {
    const rotorsim::master::ScalarVariable* input = nullptr;
    for (const auto& v : fmu->md().variables)
        if (v.causality == "input" && v.type == "Real") input = &v;
    if (!input) GTEST_SKIP() << "no Real input";
    fmi2Component c = fmu->instantiate();
    const Experiment e = default_experiment(fmu->md());
    ASSERT_EQ(initialize(api(), c, e), fmi2OK);
    const auto outputs = real_output_vrs(fmu->md());
    const auto good = run_steps(api(), c, e.start, e.step, 3, outputs).back();
    const double nan = std::nan("");
    ASSERT_EQ(api().SetReal(c, &input->value_reference, 1, &nan), fmi2OK);
    EXPECT_EQ(api().DoStep(c, e.start + 3 * e.step, e.step, fmi2True), fmi2Error);
    EXPECT_NE(fmu->log_text().find("input " + input->name), std::string::npos) << fmu->log_text();
    std::vector<double> after(outputs.size());
    EXPECT_EQ(api().GetReal(c, outputs.data(), outputs.size(), after.data()), fmi2OK);
    EXPECT_EQ(after, good);
    api().FreeInstance(c);
}

TEST_P(FmuConformance, logs_only_with_declared_categories) {
    fmi2Component c = fmu->instantiate("logger", true);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(api().DoStep(c, 0, 0.1, fmi2True), fmi2Error);
    ASSERT_EQ(initialize(api(), c, default_experiment(fmu->md())), fmi2OK);
    const fmi2String unknown[] = {"noSuchCategory"};
    EXPECT_EQ(api().SetDebugLogging(c, fmi2True, 1, unknown), fmi2Error);
    ASSERT_FALSE(fmu->log().empty());
    const std::set<std::string> declared(fmu->md().log_categories.begin(), fmu->md().log_categories.end());
    for (const auto& r : fmu->log()) {
        EXPECT_TRUE(declared.count(r.category)) << r.category;
        EXPECT_EQ(r.instance, "logger");
        EXPECT_FALSE(r.message.empty());
        EXPECT_NE(r.message.back(), '\n');
    }
    api().FreeInstance(c);
}

INSTANTIATE_TEST_SUITE_P(AllFmus, FmuConformance, testing::ValuesIn(all_fmus()), fmu_name);
