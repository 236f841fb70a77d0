#pragma once
// What one FMU binding provides to the generic export layer: identity (model identifier, GUID),
// a factory for its model, and the declaration of its variables. Each FMU's shared library links
// exactly one binding, which defines rotorsim::fmu::fmu_definition().
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "export/variable_table.hpp"
#include "model/model.hpp"

namespace rotorsim::fmu {

struct FmuDefinition {
    std::string model_identifier;
    std::string guid;
    // Build the model. `resource_dir` is the unzipped resources/ folder as a plain path (no URI),
    // empty when the importer gave none.
    std::function<std::unique_ptr<model::Model>(const std::string& resource_dir)> make_model;
    // Declare every variable of `model` (the object make_model returned) in `table`.
    std::function<void(model::Model& model, VariableTable& table)> bind_variables;
};

const FmuDefinition& fmu_definition();

// Log categories every FMU of ours declares in its <LogCategories>, in this order (the standard's
// names, facts note section 3). The export layer logs only with these.
inline const std::vector<std::string>& log_categories() {
    static const std::vector<std::string> c = {"logEvents", "logStatusWarning", "logStatusDiscard",
                                               "logStatusError", "logStatusFatal", "logAll"};
    return c;
}

}  // namespace rotorsim::fmu

