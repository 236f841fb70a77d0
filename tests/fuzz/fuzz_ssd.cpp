// libFuzzer target: master/ssp_reader.hpp read_ssd on an arbitrary .ssd (schema validation, the
// SSP rules, URI resolution confined to the folder as for an extracted .ssp, inline parameter
// sets). A valid params.ssv sits next to it, so source="params.ssv" bindings are read too.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "master/model_description.hpp"
#include "master/ssp_reader.hpp"

using namespace rotorsim::master;

namespace {
const char* kParams = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="p">
  <ssv:Parameters>
    <ssv:Parameter name="sea_state"><ssv:Integer value="4"/></ssv:Parameter>
    <ssv:Parameter name="gain"><ssv:Real value="0.5" unit="m"/></ssv:Parameter>
  </ssv:Parameters>
  <ssv:Units><ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit></ssv:Units>
</ssv:ParameterSet>
)";

// What a successful read promises scenario.cpp: components exist and stay inside the folder.
void check(const SspSystem& s, const std::string& dir) {
    if (s.components.empty()) std::abort();
    for (const auto& c : s.components)
        if (c.path.compare(0, dir.size() + 1, dir + "/") != 0) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string dir = [] {
        rotorsim::fuzz::schema_dir();  // exports ROTORSIM_SCHEMA_DIR for the reader
        rotorsim::fuzz::write_file(rotorsim::fuzz::scratch_dir() + "/params.ssv", kParams);
        return rotorsim::fuzz::scratch_dir();
    }();
    static const std::string path = dir + "/SystemStructure.ssd";
    rotorsim::fuzz::write_file(path, data, size);
    try {
        check(read_ssd(path, "fuzz.ssp: SystemStructure.ssd", dir), dir);
    } catch (const InputError&) {
    }
    return 0;
}
