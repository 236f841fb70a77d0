#pragma once
// What the modelDescription generator (packaging/mdgen.cpp) needs beyond the variable table.
// Defined only by bindings whose XML is generated; the checked XML stays the contract.
#include <string>

namespace rotorsim::fmu {

struct FmuDocumentation {
    std::string model_name;
    std::string description;
    double default_stop_time = 10.0;
    double default_step_size = 0.01;
};

const FmuDocumentation& fmu_documentation();

}  // namespace rotorsim::fmu
