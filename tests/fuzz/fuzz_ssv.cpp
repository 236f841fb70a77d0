// libFuzzer target: the .ssv reader (master/ssp_reader.hpp; .ssv files are read through the
// ParameterBindings of read_ssd, there is no separate entry point). A fixed, valid .ssd binds
// params.ssv to its component; the fuzz input is params.ssv.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "master/model_description.hpp"
#include "master/ssp_reader.hpp"

using namespace rotorsim::master;

namespace {
const char* kSsd = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="fuzz">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="c" type="application/x-fmu-sharedlibrary" source="c.fmu">
        <ssd:Connectors>
          <ssd:Connector name="x" kind="parameter"><ssc:Real unit="m"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="params.ssv" prefix="c."/>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
  <ssd:Units><ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit></ssd:Units>
</ssd:SystemStructureDescription>
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string dir = [] {
        rotorsim::fuzz::schema_dir();
        rotorsim::fuzz::write_file(rotorsim::fuzz::scratch_dir() + "/SystemStructure.ssd", kSsd);
        return rotorsim::fuzz::scratch_dir();
    }();
    static const std::string ssd = dir + "/SystemStructure.ssd";
    rotorsim::fuzz::write_file(dir + "/params.ssv", data, size);
    try {
        SspSystem s = read_ssd(ssd, "fuzz.ssp: SystemStructure.ssd", dir);
        // Every parameter read from the set carries the binding's prefix and a value type.
        for (const auto& p : s.components.at(0).parameters)
            if (p.name.compare(0, 2, "c.") != 0 || p.type.empty()) std::abort();
    } catch (const InputError&) {
    }
    return 0;
}
