// libFuzzer target: master/model_description.hpp parse_model_description on an arbitrary
// modelDescription.xml. Built twice: fuzz_model_description (FMI rules only, so the fuzzer
// reaches the checks the XSD would otherwise stop first) and fuzz_model_description_xsd
// (ROTORSIM_FUZZ_WITH_SCHEMA: validated against fmi2ModelDescription.xsd first, as the master does).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "master/model_description.hpp"

using namespace rotorsim::master;

namespace {
// What a successful parse promises the master (indices are 1-based and in range).
void check(const ModelDescription& md) {
    const std::size_t n = md.variables.size();
    auto in_range = [n](std::size_t i) { return i >= 1 && i <= n; };
    for (const auto& v : md.variables)
        if (v.derivative && !in_range(*v.derivative)) std::abort();
    for (const auto& o : md.outputs) {
        if (!in_range(o.index) || md.variables[o.index - 1].causality != "output") std::abort();
        if (o.dependencies)
            for (std::size_t d : *o.dependencies)
                if (!in_range(d)) std::abort();
    }
    for (std::size_t i : md.initial_unknowns)
        if (!in_range(i)) std::abort();
    for (std::size_t i : md.derivatives)
        if (!in_range(i) || !md.variables[i - 1].derivative) std::abort();
    if (!md.co_simulation && !md.has_model_exchange) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = rotorsim::fuzz::scratch_dir() + "/modelDescription.xml";
#ifdef ROTORSIM_FUZZ_WITH_SCHEMA
    static const std::string xsd = rotorsim::fuzz::schema_dir() + "/fmi2/fmi2ModelDescription.xsd";
#else
    static const std::string xsd;
#endif
    rotorsim::fuzz::write_file(path, data, size);
    try {
        check(parse_model_description(path, xsd, "fuzz.fmu: modelDescription.xml"));
    } catch (const InputError&) {
        // The documented outcome for bad input; anything else escaping is a finding.
    }
    return 0;
}
